package org.reknit.assist;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.reknit.model.Condition;
import org.reknit.model.SourceLocation;

/**
 * Writes proposed twins into the text of a model: each {@code s:strips="..."} is inserted into its
 * condition's start tag, found from the location the loader recorded (the end of the start tag), and the
 * namespace is declared on the root element when the model has none. Everything else (comments, layout,
 * entities) is left byte for byte, which re-serialising a DOM would not do.
 */
public final class ModelTextWriter {
    public static final String NAMESPACE = "urn:reknit:symbolic:1";
    private static final Pattern DECLARED = Pattern.compile("xmlns:([A-Za-z_][A-Za-z0-9_.-]*)\\s*=\\s*[\"']" + Pattern.quote(NAMESPACE) + "[\"']");

    /** One twin to write: the condition's location and kind (which element), and the {@code s:strips} text. */
    public record Insertion(SourceLocation location, Condition.Kind kind, String strips) { }

    private ModelTextWriter() { }

    /** The text with every insertion made; throws {@link IllegalArgumentException} when a tag is not found. */
    public static String write(String xml, List<Insertion> insertions) {
        Matcher declared = DECLARED.matcher(xml);
        String prefix = declared.find() ? declared.group(1) : freePrefix(xml);
        // Offsets and tags are indexed once: a generated model has thousands of conditions, and scanning
        // the text from its start for each of them made writing quadratic in the model's size.
        LineStarts lines = new LineStarts(xml);
        Map<Condition.Kind, int[]> tagEnds = new EnumMap<>(Condition.Kind.class);
        List<int[]> at = new ArrayList<>();
        List<String> texts = new ArrayList<>();
        for (Insertion i : insertions) {
            int[] ends = tagEnds.computeIfAbsent(i.kind(), k -> startTagNameEnds(xml, element(k)));
            int offset = nameEnd(ends, lines.offset(i.location()), i);
            at.add(new int[]{offset, at.size()});
            texts.add(" " + prefix + ":strips=\"" + escape(i.strips()) + "\"");
        }
        if (!declared.reset().find()) {
            at.add(new int[]{rootNameEnd(xml), at.size()});
            texts.add(" xmlns:" + prefix + "=\"" + NAMESPACE + "\"");
        }
        // At one offset the later insertion comes first, as it always has.
        at.sort(Comparator.comparingInt((int[] a) -> a[0]).thenComparing((int[] a) -> -a[1]));
        StringBuilder b = new StringBuilder(xml.length() + 64 * at.size());
        int copied = 0;
        for (int[] a : at) {
            b.append(xml, copied, a[0]).append(texts.get(a[1]));
            copied = a[0];
        }
        return b.append(xml, copied, xml.length()).toString();
    }

    private static String freePrefix(String xml) {
        String p = "s";
        while (xml.contains("xmlns:" + p + "=")) p = p + "s";
        return p;
    }

    private static String element(Condition.Kind kind) {
        return switch (kind) {
            case PRECONDITION -> "precondition";
            case POSTCONDITION -> "postcondition";
            case APPLICABILITY -> "applicable";
        };
    }

    /** Where the element name ends in each start tag of {@code element}, in text order. */
    private static int[] startTagNameEnds(String xml, String element) {
        Matcher m = Pattern.compile("<(?:[A-Za-z_][A-Za-z0-9_.-]*:)?" + element + "(?=[\\s/>])").matcher(xml);
        List<Integer> ends = new ArrayList<>();
        while (m.find()) ends.add(m.end());
        return ends.stream().mapToInt(Integer::intValue).toArray();
    }

    /** The name end of the last start tag that begins before {@code end}, the end of the condition's start tag. */
    private static int nameEnd(int[] nameEnds, int end, Insertion i) {
        // A tag that begins before end has its name end at or before end (the name is inside the tag).
        int k = Arrays.binarySearch(nameEnds, end);
        int last = k >= 0 ? k : -k - 2;
        if (last < 0) throw new IllegalArgumentException(i.location() + ": no <" + element(i.kind()) + "> start tag found there");
        return nameEnds[last];
    }

    private static int rootNameEnd(String xml) {
        Matcher m = Pattern.compile("<([A-Za-z_][A-Za-z0-9_.:-]*)").matcher(xml);
        int from = 0;
        while (m.find(from)) {
            int s = m.start();
            if (!xml.startsWith("<?", s) && !xml.startsWith("<!", s)) return m.end();
            from = m.end();
        }
        throw new IllegalArgumentException("no root element");
    }

    /** Character offsets of 1-based lines and columns (a column past the line's end is the line's end). */
    private static final class LineStarts {
        private final String xml;
        private final int[] starts;

        LineStarts(String xml) {
            this.xml = xml;
            List<Integer> s = new ArrayList<>();
            s.add(0);
            for (int i = 0; i < xml.length(); i++) if (xml.charAt(i) == '\n') s.add(i + 1);
            starts = s.stream().mapToInt(Integer::intValue).toArray();
        }

        int offset(SourceLocation l) {
            int i = l.line() < 1 ? 0 : l.line() > starts.length ? xml.length() : starts[l.line() - 1];
            int lineEnd = xml.indexOf('\n', i);
            if (lineEnd < 0) lineEnd = xml.length();
            return Math.min(lineEnd, i + Math.max(0, l.column()));
        }
    }

    static String escape(String s) {
        return s.replace("&", "&amp;").replace("\"", "&quot;").replace("<", "&lt;");
    }
}
