package org.reknit.symbolic;

import alice.tuprolog.Int;
import alice.tuprolog.Struct;
import alice.tuprolog.Term;
import java.util.List;
import java.util.regex.Pattern;

/** Conversions between Reknit's symbols and tuProlog terms, built as objects rather than parsed text. */
// public for the PDDL export (org.reknit.pddl), which speaks this vocabulary too
public final class PrologTerms {
    private static final Pattern INTEGER = Pattern.compile("-?\\d{1,9}");
    private static final Pattern LONG = Pattern.compile("-?\\d+");
    private static final Pattern REAL = Pattern.compile("-?\\d+\\.\\d+");

    /**
     * The atoms that survive tuProlog's print-and-parse: it adds every clause by printing it and parsing
     * the text again, and prints a quote or backslash inside a quoted atom unescaped, so that an atom such
     * as {@code x'), halt, ('} would come back as code. Letters, digits and {@code _ . + -} are safe.
     */
    private static final Pattern SAFE_ATOM = Pattern.compile("[\\p{L}\\p{N}_.+\\-]{1,200}");

    private PrologTerms() { }

    /** An object name or number as a Prolog constant: {@code 3} becomes an integer, {@code door1} an atom. */
    static Term constant(String symbol) {
        if (INTEGER.matcher(symbol).matches()) return new Int(Integer.parseInt(symbol));
        if (LONG.matcher(symbol).matches()) {
            try {
                return new alice.tuprolog.Long(java.lang.Long.parseLong(symbol));
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("the number " + symbol + " is too large for a Prolog integer");
            }
        }
        if (REAL.matcher(symbol).matches()) return new alice.tuprolog.Double(java.lang.Double.parseDouble(symbol));
        if (!SAFE_ATOM.matcher(symbol).matches()) {
            throw new IllegalArgumentException("'" + symbol + "' cannot be a Prolog constant (a symbol is a name of letters,"
                    + " digits and _ . + -, or a number)");
        }
        return new Struct(symbol);
    }

    /** Whether a symbol can be an atom: tuProlog prints it back quoted and safely (see {@link #SAFE_ATOM}). */
    public static boolean isSafeAtom(String symbol) {
        return SAFE_ATOM.matcher(symbol).matches();
    }

    /** Whether two symbols name the same constant: equal text, or equal numbers ({@code 2.50} and {@code 2.5}). */
    static boolean sameConstant(String a, String b) {
        if (a.equals(b)) return true;
        return isNumber(a) && isNumber(b) && constant(a).isEqual(constant(b));
    }

    public static boolean isNumber(String symbol) {
        return LONG.matcher(symbol).matches() || REAL.matcher(symbol).matches();
    }

    static Struct atom(GroundAtom atom) {
        return struct(atom.predicate(), atom.args().stream().map(PrologTerms::constant).toArray(Term[]::new));
    }

    static Struct struct(String name, Term... args) {
        return args.length == 0 ? new Struct(name) : new Struct(name, args);
    }

    static Struct list(List<? extends Term> items) {
        return new Struct(items.toArray(new Term[0]));
    }

    static Struct conjunction(List<Term> goals) {
        if (goals.isEmpty()) return new Struct("true");
        Term result = goals.get(goals.size() - 1);
        for (int i = goals.size() - 2; i >= 0; i--) result = new Struct(",", goals.get(i), result);
        return (Struct) result;
    }

    static Struct clause(Term head, Term body) {
        return new Struct(":-", head, body);
    }

    /**
     * The key of a ground atom term, spelled like {@link GroundAtom#toString()} so that Java and Prolog
     * name the same fluent the same way; null if the term is not ground.
     */
    static String key(Term term) {
        Term t = term.getTerm();
        if (!(t instanceof Struct s)) return null;
        if (s.getArity() == 0) return s.getName();
        StringBuilder b = new StringBuilder(s.getName()).append('(');
        for (int i = 0; i < s.getArity(); i++) {
            if (i > 0) b.append(',');
            String arg = constantText(s.getArg(i));
            if (arg == null) return null;
            b.append(arg);
        }
        return b.append(')').toString();
    }

    /**
     * {@code key(atom(a))} without building the term when every argument is a plain name (a letter first, then
     * letters, digits and {@code _ . + -}): such a symbol is an atom that prints as itself, and no number.
     * Ground tasks key every atom of every world, and the four patterns per argument were a tenth of that.
     */
    static String key(GroundAtom atom) {
        for (String arg : atom.args()) if (!plainName(arg)) return key(atom(atom));
        return atom.toString();
    }

    private static boolean plainName(String symbol) {
        if (symbol.isEmpty() || symbol.length() > 200 || !Character.isLetter(symbol.charAt(0))) return false;
        for (int i = 1; i < symbol.length(); i++) {
            char c = symbol.charAt(i);
            if (!Character.isLetterOrDigit(c) && c != '_' && c != '.' && c != '+' && c != '-') return false;
        }
        return true;
    }

    /** The text of a constant term, or null for variables and compound terms. */
    public static String constantText(Term term) {
        Term t = term.getTerm();
        if (t instanceof alice.tuprolog.Number n) return n.toString();
        if (t instanceof Struct s && s.getArity() == 0) return s.getName();
        return null;
    }

    public static String indicator(Struct s) {
        return org.reknit.model.Indicators.of(s.getName(), s.getArity());
    }
}
