package org.reknit.assist;

import java.util.ArrayList;
import java.util.List;

/**
 * A recursive-descent parser for the expressions of conditions and probes ({@link JsExpression}). Model
 * text is untrusted: the text length and the nesting depth are bounded, and anything outside the subset
 * (assignments, function literals, object literals, regular expressions...) is a {@link JsParseException}
 * with the position, never a crash. Precedence follows ECMAScript for the operators it knows.
 */
public final class JsParser {
    public static final int MAX_LENGTH = 20_000;
    public static final int MAX_DEPTH = 64;
    /** Operators in one expression: a long flat chain is not deep, but everything that walks it recurses. */
    public static final int MAX_OPERATORS = 1_000;

    private final String src;
    private int pos;
    private int depth;
    private int operators;

    private JsParser(String src) {
        this.src = src;
    }

    public static JsExpression parse(String source) {
        if (source == null) throw new JsParseException("no expression", 0);
        if (source.length() > MAX_LENGTH) {
            throw new JsParseException("the expression is longer than " + MAX_LENGTH + " characters", MAX_LENGTH);
        }
        JsParser p = new JsParser(source);
        p.skipSpace();
        JsExpression e = p.expression();
        p.skipSpace();
        if (p.pos < source.length() && source.charAt(p.pos) == ';') {
            p.pos++;
            p.skipSpace();
        }
        if (p.pos < source.length()) throw p.error("unexpected '" + source.charAt(p.pos) + "'");
        return e;
    }

    private static final String[] BINARY = {"===", "!==", "==", "!=", "<=", ">=", "&&", "||", "??", "<", ">",
            "+", "-", "*", "/", "%", "&", "|", "^"};

    private JsExpression expression() {
        enter();
        JsExpression test = binary(1);
        skipSpace();
        if (peek('?') && !peekText("??")) {
            pos++;
            JsExpression then = expression();
            expect(':');
            JsExpression otherwise = expression();
            test = new JsExpression.Conditional(test, then, otherwise);
        }
        depth--;
        return test;
    }

    private JsExpression binary(int minPrecedence) {
        enter();
        JsExpression left = unary();
        while (true) {
            skipSpace();
            String op = binaryOperator();
            if (op == null || JsExpression.Binary.precedence(op) < minPrecedence) break;
            pos += op.length();
            if (++operators > MAX_OPERATORS) throw error("the expression has more than " + MAX_OPERATORS + " operators");
            JsExpression right = binary(JsExpression.Binary.precedence(op) + 1);
            left = new JsExpression.Binary(op, left, right);
        }
        depth--;
        return left;
    }

    private String binaryOperator() {
        if (peekText("=>")) throw error("arrow functions are not read");
        for (String op : BINARY) {
            if (!peekText(op)) continue;
            // '=' alone is an assignment; '&' '|' not followed by themselves are bitwise: both read as written
            if (op.equals("<") && peekText("<<") || op.equals(">") && peekText(">>")) throw error("shift operators are not read");
            return op;
        }
        if (peekWord("instanceof")) return "instanceof";
        if (peekWord("in")) return "in";
        if (peek('=')) throw error("assignments are not conditions");
        return null;
    }

    private JsExpression unary() {
        enter();
        skipSpace();
        JsExpression e;
        if (peek('!') && !peekText("!=")) {
            pos++;
            e = new JsExpression.Unary("!", unary());
        } else if (peek('-') && !peekText("--") || peek('+') && !peekText("++")) {
            String op = String.valueOf(src.charAt(pos++));
            e = new JsExpression.Unary(op, unary());
        } else if (peekWord("typeof")) {
            pos += "typeof".length();
            e = new JsExpression.Unary("typeof", unary());
        } else if (peekText("++") || peekText("--")) {
            throw error("increments are not conditions");
        } else {
            e = postfix(primary());
        }
        depth--;
        return e;
    }

    private JsExpression postfix(JsExpression e) {
        while (true) {
            skipSpace();
            if (peek('.') && !peekText("...")) {
                pos++;
                skipSpace();
                e = new JsExpression.Member(e, identifier(), null);
            } else if (peek('[')) {
                pos++;
                JsExpression key = expression();
                expect(']');
                e = key instanceof JsExpression.Constant l && l.kind() == JsExpression.Constant.Kind.STRING
                        && l.text().matches("[A-Za-z_$][A-Za-z0-9_$]*")
                        ? new JsExpression.Member(e, l.text(), null) : new JsExpression.Member(e, null, key);
            } else if (peek('(')) {
                pos++;
                List<JsExpression> args = new ArrayList<>();
                skipSpace();
                if (!peek(')')) {
                    do {
                        args.add(expression());
                        skipSpace();
                    } while (consume(','));
                }
                expect(')');
                e = new JsExpression.Call(e, args);
            } else {
                return e;
            }
        }
    }

    private JsExpression primary() {
        skipSpace();
        if (pos >= src.length()) throw error("the expression ends too early");
        char c = src.charAt(pos);
        if (c == '(') {
            pos++;
            JsExpression e = expression();
            expect(')');
            return e;
        }
        if (c == '"' || c == '\'') return string(c);
        if (Character.isDigit(c) || c == '.' && pos + 1 < src.length() && Character.isDigit(src.charAt(pos + 1))) return number();
        if (isIdentifierStart(c)) {
            String id = identifier();
            return switch (id) {
                case "true" -> new JsExpression.Constant(JsExpression.Constant.Kind.TRUE, id);
                case "false" -> new JsExpression.Constant(JsExpression.Constant.Kind.FALSE, id);
                case "null" -> new JsExpression.Constant(JsExpression.Constant.Kind.NULL, id);
                case "undefined" -> new JsExpression.Constant(JsExpression.Constant.Kind.UNDEFINED, id);
                case "function", "new", "class", "this", "var", "let", "const", "delete", "void", "yield", "await" ->
                        throw error("'" + id + "' is not read");
                default -> new JsExpression.Name(id);
            };
        }
        throw error("unexpected '" + c + "'");
    }

    private JsExpression string(char quote) {
        int start = pos++;
        StringBuilder b = new StringBuilder();
        while (pos < src.length() && src.charAt(pos) != quote) {
            char c = src.charAt(pos++);
            if (c == '\\') {
                if (pos >= src.length()) break;
                char n = src.charAt(pos++);
                switch (n) {
                    case 'n' -> b.append('\n');
                    case 't' -> b.append('\t');
                    case 'u', 'x' -> throw new JsParseException("escape \\" + n + " is not read", pos);
                    default -> b.append(n);
                }
            } else {
                if (c == '\n') throw new JsParseException("a string ends at the line's end", pos);
                b.append(c);
            }
        }
        if (pos >= src.length()) throw new JsParseException("a string that does not end", start);
        pos++;
        return new JsExpression.Constant(JsExpression.Constant.Kind.STRING, b.toString());
    }

    private JsExpression number() {
        int start = pos;
        while (pos < src.length() && (Character.isLetterOrDigit(src.charAt(pos)) || src.charAt(pos) == '.')) pos++;
        String text = src.substring(start, pos);
        try {
            double d = Double.parseDouble(text);
            return new JsExpression.Constant(JsExpression.Constant.Kind.NUMBER, canonical(d));
        } catch (NumberFormatException e) {
            throw new JsParseException("the number '" + text + "' is not read", start);
        }
    }

    static String canonical(double d) {
        return d == Math.rint(d) && !Double.isInfinite(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : Double.toString(d);
    }

    private String identifier() {
        if (pos >= src.length() || !isIdentifierStart(src.charAt(pos))) throw error("a name was expected");
        int start = pos;
        while (pos < src.length() && (isIdentifierStart(src.charAt(pos)) || Character.isDigit(src.charAt(pos)))) pos++;
        return src.substring(start, pos);
    }

    private static boolean isIdentifierStart(char c) {
        return Character.isLetter(c) || c == '_' || c == '$';
    }

    private void enter() {
        if (++depth > MAX_DEPTH) throw error("the expression is nested deeper than " + MAX_DEPTH + " levels");
    }

    private void skipSpace() {
        while (pos < src.length()) {
            char c = src.charAt(pos);
            if (Character.isWhitespace(c)) {
                pos++;
            } else if (peekText("//")) {
                while (pos < src.length() && src.charAt(pos) != '\n') pos++;
            } else if (peekText("/*")) {
                int end = src.indexOf("*/", pos + 2);
                if (end < 0) throw error("a comment that does not end");
                pos = end + 2;
            } else {
                return;
            }
        }
    }

    private boolean peek(char c) {
        return pos < src.length() && src.charAt(pos) == c;
    }

    private boolean peekText(String s) {
        return src.startsWith(s, pos);
    }

    private boolean peekWord(String w) {
        return peekText(w) && (pos + w.length() >= src.length() || !(Character.isLetterOrDigit(src.charAt(pos + w.length()))
                || src.charAt(pos + w.length()) == '_' || src.charAt(pos + w.length()) == '$'));
    }

    private boolean consume(char c) {
        skipSpace();
        if (!peek(c)) return false;
        pos++;
        return true;
    }

    private void expect(char c) {
        skipSpace();
        if (!peek(c)) throw error("'" + c + "' expected");
        pos++;
    }

    private JsParseException error(String message) {
        return new JsParseException(message, pos);
    }
}
