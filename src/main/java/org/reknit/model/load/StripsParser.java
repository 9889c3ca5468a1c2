package org.reknit.model.load;

import java.util.ArrayList;
import java.util.List;
import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Term;

/**
 * Parses the {@code s:strips} grammar of the contract (section 2): {@code literal ("," literal)*}.
 * In pattern mode (fluent declarations) a variable may carry a type, {@code R:Room}, and {@code not} and
 * {@code ?slot} are not allowed.
 */
final class StripsParser {
    private final String text;
    private final boolean pattern;
    private int pos;

    private StripsParser(String text, boolean pattern) {
        this.text = text;
        this.pattern = pattern;
    }

    static List<Literal> parseCondition(String text) throws StripsSyntaxException {
        StripsParser p = new StripsParser(text, false);
        List<Literal> literals = new ArrayList<>();
        p.skipSpace();
        if (p.atEnd()) throw new StripsSyntaxException("the condition is empty");
        literals.add(p.literal());
        while (p.accept(',')) {
            literals.add(p.literal());
        }
        p.expectEnd();
        return literals;
    }

    static Atom parsePattern(String text) throws StripsSyntaxException {
        StripsParser p = new StripsParser(text, true);
        p.skipSpace();
        if (p.atEnd()) throw new StripsSyntaxException("the fluent pattern is empty");
        Atom atom = p.atom();
        p.expectEnd();
        return atom;
    }

    private Literal literal() throws StripsSyntaxException {
        skipSpace();
        String word = peekWord();
        if ("not".equals(word)) {
            pos += 3;
            skipSpace();
            if (atEnd() || !isNameStart(text.charAt(pos))) throw error("expected an atom after 'not'");
            return new Literal(false, atom());
        }
        return new Literal(true, atom());
    }

    private Atom atom() throws StripsSyntaxException {
        skipSpace();
        if (atEnd()) throw error("expected a predicate name");
        char c = text.charAt(pos);
        if (!Character.isLowerCase(c)) {
            throw error("a predicate name must start with a lower-case letter");
        }
        String name = word();
        List<Term> args = new ArrayList<>();
        if (accept('(')) {
            args.add(arg());
            while (accept(',')) args.add(arg());
            if (!accept(')')) throw error("expected ',' or ')'");
        }
        return new Atom(name, args);
    }

    private Term arg() throws StripsSyntaxException {
        skipSpace();
        if (atEnd()) throw error("expected an argument");
        char c = text.charAt(pos);
        if (c == '?') {
            if (pattern) throw error("a fluent pattern takes variables such as D:Door, not ?slot");
            pos++;
            if (atEnd() || !isNameStart(text.charAt(pos))) throw error("expected a slot name after '?'");
            return new Term.TaskSlot(word());
        }
        if (Character.isDigit(c) || c == '-') {
            return new Term.Constant(number());
        }
        if (Character.isUpperCase(c) || c == '_') {
            String name = word();
            String type = null;
            if (pattern && accept(':')) {
                skipSpace();
                if (atEnd() || !isNameStart(text.charAt(pos))) throw error("expected a type name after ':'");
                type = dottedWord();
            }
            return new Term.Variable(name, type);
        }
        if (Character.isLowerCase(c)) {
            return new Term.Constant(word());
        }
        throw error("unexpected '" + c + "'");
    }

    private String number() throws StripsSyntaxException {
        int start = pos;
        if (text.charAt(pos) == '-') pos++;
        int digits = pos;
        while (!atEnd() && Character.isDigit(text.charAt(pos))) pos++;
        if (pos == digits) throw error("expected a number");
        if (pos + 1 < text.length() && text.charAt(pos) == '.' && Character.isDigit(text.charAt(pos + 1))) {
            pos++;
            while (!atEnd() && Character.isDigit(text.charAt(pos))) pos++;
        }
        return text.substring(start, pos);
    }

    private String word() {
        int start = pos;
        while (!atEnd() && isNamePart(text.charAt(pos))) pos++;
        return text.substring(start, pos);
    }

    private String dottedWord() {
        int start = pos;
        while (!atEnd() && (isNamePart(text.charAt(pos)) || text.charAt(pos) == '.')) pos++;
        return text.substring(start, pos);
    }

    private String peekWord() {
        int save = pos;
        String w = atEnd() || !isNameStart(text.charAt(pos)) ? "" : word();
        pos = save;
        return w;
    }

    private boolean accept(char c) {
        skipSpace();
        if (!atEnd() && text.charAt(pos) == c) {
            pos++;
            return true;
        }
        return false;
    }

    private void expectEnd() throws StripsSyntaxException {
        skipSpace();
        if (!atEnd()) throw error("unexpected '" + text.charAt(pos) + "'" + (pattern ? "" : " (literals are separated by ',')"));
    }

    private void skipSpace() {
        while (!atEnd() && Character.isWhitespace(text.charAt(pos))) pos++;
    }

    private boolean atEnd() {
        return pos >= text.length();
    }

    private StripsSyntaxException error(String what) {
        return new StripsSyntaxException(what + " at character " + (pos + 1));
    }

    private static boolean isNameStart(char c) {
        return Character.isLetter(c) || c == '_';
    }

    private static boolean isNamePart(char c) {
        return Character.isLetterOrDigit(c) || c == '_';
    }
}
