package org.reknit.model.load;

import java.util.Set;
import org.reknit.model.SourceLocation;

/**
 * Counts the attributes of each start tag, and the namespace declarations of the document, before the XML
 * parser reads it: the JDK's parser checks each namespace declaration of an element against all the
 * earlier ones (quadratic), and refuses too many attributes only with its own wording and bound. The lengths
 * of names are checked here too, before the schema's regular expressions see them. One linear
 * pass over the text; comments, CDATA sections and processing instructions are skipped. Text the scan
 * cannot follow is left to the parser, which reports it.
 */
final class StartTagScan {
    /**
     * Attributes that hold names or lists of names. The schema checks such values with regular expressions
     * whose cost grows faster than their length (a 3 MB id kept the validator busy for minutes).
     */
    private static final Set<String> NAME_ATTRIBUTES = Set.of("about", "id", "name", "type", "goal", "task", "slot",
            "requires", "model");
    private static final int MAX_ATTRIBUTE_NAME = 16;
    private final String text;
    private final String file;
    private final LoaderLimits limits;
    private int i;
    private int declarations;

    private StartTagScan(String text, String file, LoaderLimits limits) {
        this.text = text;
        this.file = file;
        this.limits = limits;
    }

    static void check(String text, String file, LoaderLimits limits) throws FatalModelProblem {
        new StartTagScan(text, file, limits).run();
    }

    private void run() throws FatalModelProblem {
        while ((i = text.indexOf('<', i)) >= 0) {
            // the character after '<' tells the kinds apart: most are start tags, tried for no other kind first
            switch (i + 1 < text.length() ? text.charAt(i + 1) : '\0') {
                case '!' -> {
                    if (!skipPast("<!--", "-->") && !skipPast("<![CDATA[", "]]>")) i += 2;
                }
                case '?' -> skipPast("<?", "?>");
                case '/' -> i += 2;
                default -> {
                    if (!startTag(i)) return;
                }
            }
        }
    }

    /** At {@code open}: moves past {@code close}; false when the text here does not start with {@code open}. */
    private boolean skipPast(String open, String close) {
        if (!text.startsWith(open, i)) return false;
        int end = text.indexOf(close, i + open.length());
        i = end < 0 ? text.length() : end + close.length();
        return true;
    }

    /** Reads one start tag's attributes; false when the tag is not well-formed (the parser will say how). */
    private boolean startTag(int tag) throws FatalModelProblem {
        i++;
        while (i < text.length() && !endsTagName(text.charAt(i))) i++;
        int attributes = 0;
        while (true) {
            skipSpace();
            if (i >= text.length()) return false;
            char c = text.charAt(i);
            if (c == '>' || c == '/') {
                i++;
                return true;
            }
            int nameStart = i;
            while (i < text.length() && !endsName(text.charAt(i))) i++;
            int nameEnd = i;
            if (++attributes > limits.maxAttributes()) {
                throw new FatalModelProblem(at(tag), "an element has more than " + limits.maxAttributes()
                        + " attributes (LoaderLimits.maxAttributes); the file is not read further");
            }
            if (declaresNamespace(nameStart, nameEnd)) {
                if (++declarations > limits.maxNamespaceDeclarations()) {
                    throw new FatalModelProblem(at(nameStart), "the file declares more than " + limits.maxNamespaceDeclarations()
                            + " XML namespaces (LoaderLimits.maxNamespaceDeclarations); the file is not read further");
                }
            }
            skipSpace();
            if (i >= text.length() || text.charAt(i) != '=') return false;
            i++;
            skipSpace();
            if (i >= text.length() || (text.charAt(i) != '"' && text.charAt(i) != '\'')) return false;
            int close = text.indexOf(text.charAt(i), i + 1);
            if (close < 0) return false;
            // a value no longer than a name cannot hold a name too long: most values, and no attribute name to look up
            if (close - (i + 1) > limits.maxNameLength()) {
                String name = text.substring(nameStart, Math.min(nameEnd, nameStart + MAX_ATTRIBUTE_NAME));
                if (NAME_ATTRIBUTES.contains(name)) checkNameLengths(name, i + 1, close);
            }
            i = close + 1;
        }
    }

    /** {@code xmlns} or {@code xmlns:prefix}, read in place (no string made for each attribute). */
    private boolean declaresNamespace(int nameStart, int nameEnd) {
        return text.startsWith("xmlns", nameStart) && (nameEnd - nameStart == 5 || text.charAt(nameStart + 5) == ':');
    }

    private static boolean endsTagName(char c) {
        return isSpace(c) || c == '>' || c == '/';
    }

    private static boolean endsName(char c) {
        return endsTagName(c) || c == '=';
    }

    /** Each name in the value (some attributes hold a list) must fit {@link LoaderLimits#maxNameLength()}. */
    private void checkNameLengths(String attribute, int from, int to) throws FatalModelProblem {
        int start = from;
        for (int k = from; k <= to; k++) {
            if (k < to && !isSpace(text.charAt(k))) continue;
            if (k - start > limits.maxNameLength()) {
                throw new FatalModelProblem(at(start), attribute + "=\"" + text.substring(start, Math.min(k, start + 40)) + "...\" holds a name "
                        + (k - start) + " characters long; names longer than " + limits.maxNameLength()
                        + " characters are refused (LoaderLimits.maxNameLength); the file is not read further");
            }
            start = k + 1;
        }
    }

    private void skipSpace() {
        while (i < text.length() && isSpace(text.charAt(i))) i++;
    }

    private static boolean isSpace(char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r';
    }

    private SourceLocation at(int index) {
        int line = 1;
        int lineStart = 0;
        for (int k = 0; k < index; k++) {
            if (text.charAt(k) == '\n') {
                line++;
                lineStart = k + 1;
            }
        }
        return new SourceLocation(file, line, index - lineStart + 1);
    }
}
