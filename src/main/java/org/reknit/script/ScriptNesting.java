package org.reknit.script;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.Optional;
import java.util.Set;

/**
 * Reknit's own bound on how deeply a script's brackets nest, checked before GraalJS parses it. GraalJS's parser
 * is recursive and gives up only when the thread's stack runs out, which happens at a depth that depends on the
 * JVM (Java 17 refuses a thousand parentheses, Java 25 takes them): a fixed bound makes a model valid or not
 * whatever the JVM. The scan is lexical: brackets inside strings, template text, comments and regular
 * expression literals do not count.
 */
final class ScriptNesting {
    /** Deeper than any script in the corpus needs, and far below what the parser takes on Java 17 and 25. */
    static final int MAX_DEPTH = 100;

    /** After one of these words a '/' starts a regular expression, not a division. */
    private static final Set<String> BEFORE_EXPRESSION = Set.of("return", "typeof", "instanceof", "in", "of",
            "new", "delete", "void", "throw", "case", "do", "else", "yield", "await");

    private ScriptNesting() { }

    /** {@return the SYNTAX message for a source whose brackets nest more than {@link #MAX_DEPTH} deep, if they do} */
    static Optional<String> tooDeep(String source) {
        if (source.length() <= MAX_DEPTH) return Optional.empty();  // too short to open that many brackets
        return new Scan(source).firstTooDeepLine().map(line ->
                "line " + line + ": nested too deeply to parse (brackets more than " + MAX_DEPTH + " deep)");
    }

    /** After one of these words a '{' opens a block, not an object literal. */
    private static final Set<String> BEFORE_BLOCK = Set.of("else", "do", "try", "finally");

    /**
     * The character ranges of a source's blocks and function bodies ({@code [open, close]} of their braces, in the
     * order they close): a function that starts inside one closes over a scope other than the global one. Object
     * literals' and class bodies' braces are not among them (a class's methods close over its scope, which holds
     * only the class). A '{' opens a block or body after ')', '=>', else/do/try/finally, or where a statement starts.
     *
     * @param source a script
     * @return the ranges, as pairs of character indexes
     */
    static java.util.List<int[]> scopes(String source) {
        Scan scan = new Scan(source);
        scan.scopes = new java.util.ArrayList<>();
        scan.firstTooDeepLine(Integer.MAX_VALUE);
        return scan.scopes;
    }

    private static final class Scan {
        private final String s;
        private int i;
        private int line = 1;
        /** One entry per open bracket: whether it is a template literal's {@code ${}. */
        private final Deque<Boolean> open = new ArrayDeque<>();
        /** Whether a '/' here would start a regular expression. */
        private boolean expressionExpected = true;
        /** Null unless {@link #scopes} asked: the ranges found, and per open bracket its start, or -1 if no scope. */
        private java.util.List<int[]> scopes;
        private final Deque<Integer> starts = new ArrayDeque<>();
        /** The last significant token: a character, or a word. */
        private String previous = ";";

        Scan(String source) {
            this.s = source;
        }

        Optional<Integer> firstTooDeepLine() {
            return firstTooDeepLine(MAX_DEPTH);
        }

        private boolean opensScope() {
            return previous.equals(")") || previous.equals("=>") || previous.equals(";") || previous.equals("{")
                    || previous.equals("}") || BEFORE_BLOCK.contains(previous);
        }

        private Optional<Integer> firstTooDeepLine(int maxDepth) {
            while (i < s.length()) {
                char c = s.charAt(i);
                if (c == '\n') {
                    line++;
                    i++;
                } else if (Character.isWhitespace(c)) {
                    i++;
                } else if (c == '/' && at(1) == '/') {
                    while (i < s.length() && s.charAt(i) != '\n') i++;
                } else if (c == '/' && at(1) == '*') {
                    skipBlockComment();
                } else if (c == '\'' || c == '"') {
                    skipQuoted(c);
                    expressionExpected = false;
                    previous = "'";
                } else if (c == '`') {
                    i++;
                    if (templateText()) return Optional.of(line);
                } else if (c == '/' && expressionExpected) {
                    skipRegex();
                    expressionExpected = false;
                    previous = "/";
                } else if (c == '(' || c == '[' || c == '{') {
                    if (scopes != null) starts.push(c == '{' && opensScope() ? i : -1);
                    open.push(false);
                    if (open.size() > maxDepth) return Optional.of(line);
                    i++;
                    expressionExpected = true;
                    previous = String.valueOf(c);
                } else if (c == ')' || c == ']' || c == '}') {
                    if (scopes != null && !starts.isEmpty()) {
                        int start = starts.pop();
                        if (start >= 0) scopes.add(new int[]{start, i});
                    }
                    i++;
                    boolean template = !open.isEmpty() && open.pop();
                    if (template && templateText()) return Optional.of(line);
                    expressionExpected = false;
                    previous = String.valueOf(c);
                } else if (Character.isJavaIdentifierPart(c)) {
                    int start = i;
                    while (i < s.length() && Character.isJavaIdentifierPart(s.charAt(i))) i++;
                    previous = s.substring(start, i);
                    expressionExpected = BEFORE_EXPRESSION.contains(previous);
                } else {
                    i++;
                    expressionExpected = true;
                    previous = c == '=' && i < s.length() && s.charAt(i) == '>' ? "=>" : String.valueOf(c);
                    if (previous.equals("=>")) i++;
                }
            }
            return Optional.empty();
        }

        private char at(int ahead) {
            return i + ahead < s.length() ? s.charAt(i + ahead) : '\0';
        }

        private void skipBlockComment() {
            i += 2;
            while (i < s.length() && !(s.charAt(i) == '*' && at(1) == '/')) {
                if (s.charAt(i) == '\n') line++;
                i++;
            }
            i += 2;
        }

        private void skipQuoted(char quote) {
            i++;
            while (i < s.length() && s.charAt(i) != quote && s.charAt(i) != '\n') {
                i += s.charAt(i) == '\\' ? 2 : 1;
            }
            i++;
        }

        private void skipRegex() {
            i++;
            boolean inClass = false;
            while (i < s.length() && s.charAt(i) != '\n') {
                char c = s.charAt(i);
                if (c == '\\') {
                    i += 2;
                    continue;
                }
                i++;
                if (c == '[') inClass = true;
                else if (c == ']') inClass = false;
                else if (c == '/' && !inClass) break;
            }
        }

        /**
         * Reads template text up to its closing backquote, or into a {@code ${}, which opens a bracket.
         * Returns whether that bracket is one too deep.
         */
        private boolean templateText() {
            while (i < s.length()) {
                char c = s.charAt(i);
                if (c == '\\') {
                    i += 2;
                    continue;
                }
                if (c == '\n') line++;
                i++;
                if (c == '`') {
                    expressionExpected = false;
                    return false;
                }
                if (c == '$' && i < s.length() && s.charAt(i) == '{') {
                    i++;
                    if (scopes != null) starts.push(-1);
                    open.push(true);
                    expressionExpected = true;
                    return open.size() > MAX_DEPTH;
                }
            }
            return false;
        }
    }
}
