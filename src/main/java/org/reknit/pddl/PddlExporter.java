package org.reknit.pddl;

import alice.tuprolog.Struct;
import alice.tuprolog.Var;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Term;
import org.reknit.symbolic.GroundAtom;
import org.reknit.symbolic.OperatorSchema;
import org.reknit.symbolic.Parameter;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.symbolic.PrologTerms;
import org.reknit.symbolic.RuleSet;
import org.reknit.symbolic.Vocabulary;

/**
 * Writes a planning problem as PDDL (STRIPS with {@code :typing}), for cross-checking with external planners.
 *
 * <ul>
 *   <li>Negative literals need {@code :negative-preconditions}; {@link #positiveOnly()} instead compiles negated
 *       fluents into complement predicates {@code not-p} (for planners such as pyperplan that lack it).</li>
 *   <li>Rules become {@code :derived} axioms when every clause is a conjunction of fluent, derived, {@code =} and
 *       {@code \=} literals (negated atoms allowed) with distinct variables in the head; anything else
 *       (disjunction, arithmetic, constants in the head, ...) raises {@link IllegalArgumentException} naming
 *       the clause. Body variables that are not in the head are existential.</li>
 *   <li>Existential goal variables become {@code (exists (?v) ...)} over all objects (goal variables carry no
 *       type), needing {@code :existential-preconditions}. As in the planner, a variable that occurs only in
 *       negative literals is scoped inside each negation: {@code not p(X)} reads "no p holds".</li>
 *   <li>Numbers are not PDDL names: {@code 3} is written {@code n3} ({@code -3} as {@code n-3}), consistently
 *       in domain and problem; plans read back through {@link #objectFor(String)}.</li>
 *   <li>Predicate arguments are typed {@code object}: the problem does not declare predicate signatures.</li>
 * </ul>
 */
public final class PddlExporter {
    private final boolean compileNegations;

    public PddlExporter() {
        this(false);
    }

    private PddlExporter(boolean compileNegations) {
        this.compileNegations = compileNegations;
    }

    /** An exporter that writes no negative literal: negated fluents become complement predicates. */
    public static PddlExporter positiveOnly() {
        return new PddlExporter(true);
    }

    public String domain(PlanningProblem problem) {
        return domain(problem, "reknit");
    }

    public String problem(PlanningProblem problem) {
        return problem(problem, "reknit", "reknit-problem");
    }

    public String domain(PlanningProblem problem, String domainName) {
        Vocabulary vocabulary = Vocabulary.check(problem);
        Context cx = new Context(problem, vocabulary);
        StringBuilder body = new StringBuilder();
        for (OperatorSchema op : problem.operators()) body.append(cx.action(op));
        String derived = cx.derivedAxioms();
        cx.goal(); // the goal's negations and existentials are requirements of the domain

        StringBuilder out = new StringBuilder();
        out.append("(define (domain ").append(domainName).append(")\n");
        out.append("  (:requirements ").append(String.join(" ", cx.requirements())).append(")\n");
        out.append("  (:types ").append(String.join(" ", cx.typeNames())).append(" - object)\n");
        Set<String> constants = cx.domainConstants();
        if (!constants.isEmpty()) {
            out.append("  (:constants");
            for (String c : constants) out.append(' ').append(name(c)).append(" - ").append(cx.typeOf(c));
            out.append(")\n");
        }
        out.append("  (:predicates");
        for (String indicator : cx.predicates()) out.append("\n    ").append(signature(indicator));
        out.append(")\n");
        out.append(derived);
        out.append(body);
        out.append(")\n");
        return out.toString();
    }

    public String problem(PlanningProblem problem, String domainName, String problemName) {
        Vocabulary vocabulary = Vocabulary.check(problem);
        Context cx = new Context(problem, vocabulary);
        StringBuilder out = new StringBuilder();
        out.append("(define (problem ").append(problemName).append(")\n");
        out.append("  (:domain ").append(domainName).append(")\n");
        Set<String> constants = cx.domainConstants();
        out.append("  (:objects");
        for (Map.Entry<String, List<String>> e : problem.objectsByType().entrySet()) {
            for (String o : e.getValue()) {
                if (!constants.contains(o)) out.append(' ').append(name(o)).append(" - ").append(typeName(e.getKey()));
            }
        }
        out.append(")\n");
        out.append("  (:init");
        for (GroundAtom a : problem.initial()) {
            if (vocabulary.isFluent(a.indicator())) out.append("\n    ").append(ground(a));
        }
        for (GroundAtom a : cx.complementInit()) out.append("\n    ").append(ground(a));
        out.append(")\n");
        out.append("  (:goal ").append(cx.goal()).append(")\n");
        out.append(")\n");
        return out.toString();
    }

    /** The PDDL name of an object or number. */
    public static String name(String symbol) {
        if (PrologTerms.isNumber(symbol)) return "n" + symbol.replace('.', '_');
        return legal(symbol);
    }

    /**
     * A PDDL name for any Prolog atom: lower case letters, digits, {@code -} and {@code _} after a letter. Other
     * characters become {@code _xHH_} (hex code). Readable rather than injective in every case: an export
     * whose objects would share a name is refused.
     */
    static String legal(String symbol) {
        String lower = symbol.toLowerCase(Locale.ROOT);
        if (lower.matches("[a-z][a-z0-9_-]*")) return lower;
        StringBuilder b = new StringBuilder(lower.isEmpty() || !Character.isLetter(lower.charAt(0)) ? "s_" : "");
        for (char c : lower.toCharArray()) {
            if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-') b.append(c);
            else b.append("_x").append(Integer.toHexString(c)).append('_');
        }
        return b.toString();
    }

    /** The object a PDDL name read back from an external plan stands for, among {@code problem}'s objects. */
    public static String objectFor(PlanningProblem problem, String pddlName) {
        for (List<String> objects : problem.objectsByType().values()) {
            for (String o : objects) if (name(o).equalsIgnoreCase(pddlName)) return o;
        }
        return pddlName;
    }

    /** Same as {@link #objectFor(PlanningProblem, String)} for callers without the problem: inverts {@link #name}. */
    public static String objectFor(String pddlName) {
        if (pddlName.matches("n-?\\d+(_\\d+)?")) return pddlName.substring(1).replace('_', '.');
        return pddlName;
    }

    static String typeName(String type) {
        return legal(type);
    }

    private static String signature(String indicator) {
        int slash = indicator.lastIndexOf('/');
        int arity = Integer.parseInt(indicator.substring(slash + 1));
        StringBuilder b = new StringBuilder("(").append(indicator, 0, slash);
        for (int i = 0; i < arity; i++) b.append(" ?a").append(i).append(" - object");
        return b.append(')').toString();
    }

    private static String ground(GroundAtom a) {
        StringBuilder b = new StringBuilder("(").append(a.predicate());
        for (String arg : a.args()) b.append(' ').append(name(arg));
        return b.append(')').toString();
    }

    private static String complement(String predicate) {
        return "not-" + predicate;
    }

    /** Per-export bookkeeping: which requirements, constants and complement predicates are needed. */
    private final class Context {
        private final PlanningProblem problem;
        private final Vocabulary vocabulary;
        private final Set<String> requirements = new LinkedHashSet<>(List.of(":strips", ":typing"));
        private final Set<String> negated = new LinkedHashSet<>();
        private final Map<String, String> typeByObject = new HashMap<>();

        Context(PlanningProblem problem, Vocabulary vocabulary) {
            this.problem = problem;
            this.vocabulary = vocabulary;
            Map<String, String> symbolByName = new HashMap<>();
            problem.objectsByType().forEach((type, objects) -> {
                for (String o : objects) {
                    String clash = symbolByName.putIfAbsent(name(o), o);
                    if (clash != null && !clash.equals(o)) {
                        throw new IllegalArgumentException("PDDL export: objects " + clash + " and " + o
                                + " would both be named " + name(o));
                    }
                    String old = typeByObject.putIfAbsent(o, type);
                    if (old != null && !old.equals(type)) {
                        throw new IllegalArgumentException("PDDL export: object " + o + " has two types, " + old
                                + " and " + type);
                    }
                }
            });
            if (compileNegations) {
                if (!vocabulary.derived().isEmpty()) {
                    throw new IllegalArgumentException("PDDL export: negations cannot be compiled away with derived predicates");
                }
                for (OperatorSchema op : problem.operators()) {
                    for (Literal l : op.precondition()) if (!l.positive()) negated.add(l.atom().indicator());
                }
                for (Literal l : problem.goal()) if (!l.positive()) negated.add(l.atom().indicator());
            }
        }

        Set<String> requirements() {
            return requirements;
        }

        List<String> typeNames() {
            Set<String> types = new LinkedHashSet<>();
            problem.objectsByType().keySet().forEach(t -> types.add(typeName(t)));
            for (OperatorSchema op : problem.operators()) for (Parameter p : op.parameters()) types.add(typeName(p.type()));
            types.remove("object");
            return new ArrayList<>(types);
        }

        String typeOf(String object) {
            String type = typeByObject.get(object);
            return type == null ? "object" : typeName(type);
        }

        Set<String> predicates() {
            Set<String> sorted = new java.util.TreeSet<>(vocabulary.fluents());
            sorted.addAll(vocabulary.derived());
            for (String n : negated) {
                int slash = n.lastIndexOf('/');
                sorted.add(complement(n.substring(0, slash)) + n.substring(slash));
            }
            return sorted;
        }

        /** Objects named in operators or rules must be domain constants. */
        Set<String> domainConstants() {
            Set<String> out = new LinkedHashSet<>();
            for (OperatorSchema op : problem.operators()) {
                List<Atom> atoms = new ArrayList<>(op.addEffects());
                atoms.addAll(op.deleteEffects());
                op.precondition().forEach(l -> atoms.add(l.atom()));
                for (Atom a : atoms) for (Term t : a.args()) if (t instanceof Term.Constant c) out.add(c.name());
            }
            for (Struct clause : vocabulary.rules().clauses()) collectConstants(clause, out);
            return out;
        }

        private void collectConstants(alice.tuprolog.Term t, Set<String> out) {
            alice.tuprolog.Term term = t.getTerm();
            if (term instanceof alice.tuprolog.Number n) out.add(n.toString());
            else if (term instanceof Struct s) {
                if (s.getArity() == 0) {
                    if (typeByObject.containsKey(s.getName())) out.add(s.getName());
                } else {
                    for (int i = 0; i < s.getArity(); i++) collectConstants(s.getArg(i), out);
                }
            }
        }

        String action(OperatorSchema op) {
            StringBuilder b = new StringBuilder("  (:action ").append(op.name()).append("\n    :parameters (");
            List<String> params = new ArrayList<>();
            for (Parameter p : op.parameters()) params.add("?" + p.name() + " - " + typeName(p.type()));
            b.append(String.join(" ", params)).append(")\n");
            List<String> pre = new ArrayList<>();
            for (Literal l : op.precondition()) pre.add(literal(l.positive(), l.atom()));
            // always written, even empty: pyperplan's parser requires the keyword
            b.append("    :precondition (and").append(pre.isEmpty() ? "" : " " + String.join(" ", pre)).append(")\n");
            b.append("    :effect (and");
            for (Atom a : op.addEffects()) {
                b.append(' ').append(atom(a));
                if (negated.contains(a.indicator())) b.append(" (not ").append(atom(complement(a.predicate()), a)).append(')');
            }
            for (Atom a : op.deleteEffects()) {
                b.append(" (not ").append(atom(a)).append(')');
                if (negated.contains(a.indicator())) b.append(' ').append(atom(complement(a.predicate()), a));
            }
            return b.append("))\n").toString();
        }

        private String literal(boolean positive, Atom a) {
            String indicator = a.indicator();
            if (indicator.equals("=/2") || indicator.equals("\\=/2")) {
                requirements.add(":equality");
                boolean equal = indicator.equals("=/2") == positive;
                String eq = "(= " + arg(a.args().get(0)) + " " + arg(a.args().get(1)) + ")";
                if (!equal) requireNegation();
                return equal ? eq : "(not " + eq + ")";
            }
            if (vocabulary.kind(indicator) == Vocabulary.Kind.BUILTIN) {
                throw new IllegalArgumentException("PDDL export: builtin " + indicator + " in " + a + " is not expressible");
            }
            if (positive) return atom(a);
            if (negated.contains(indicator)) return atom(complement(a.predicate()), a);
            requireNegation();
            return "(not " + atom(a) + ")";
        }

        private void requireNegation() {
            if (compileNegations) throw new IllegalArgumentException("PDDL export: this negation cannot be compiled away");
            requirements.add(":negative-preconditions");
        }

        private String atom(Atom a) {
            return atom(a.predicate(), a);
        }

        private String atom(String predicate, Atom a) {
            StringBuilder b = new StringBuilder("(").append(predicate);
            for (Term t : a.args()) b.append(' ').append(arg(t));
            return b.append(')').toString();
        }

        private String arg(Term t) {
            if (t instanceof Term.Constant c) return name(c.name());
            if (t instanceof Term.TaskSlot r) return "?" + r.slot();
            return "?" + legal(((Term.Variable) t).name());
        }

        List<GroundAtom> complementInit() {
            List<GroundAtom> out = new ArrayList<>();
            Set<String> symbols = new java.util.TreeSet<>(typeByObject.keySet());
            symbols.addAll(domainConstants());
            for (GroundAtom a : problem.initial()) symbols.addAll(a.args());
            List<String> objects = new ArrayList<>(symbols);
            for (String indicator : negated) {
                int slash = indicator.lastIndexOf('/');
                String predicate = indicator.substring(0, slash);
                int arity = Integer.parseInt(indicator.substring(slash + 1));
                for (List<String> args : tuples(objects, arity)) {
                    if (!problem.initial().contains(new GroundAtom(predicate, args))) {
                        out.add(new GroundAtom(complement(predicate), args));
                    }
                }
            }
            return out;
        }

        String goal() {
            Set<String> positiveVars = new LinkedHashSet<>();
            List<String> parts = new ArrayList<>();
            for (Literal l : problem.goal()) {
                if (l.positive()) variables(l.atom(), positiveVars);
            }
            for (Literal l : problem.goal()) {
                if (l.positive()) {
                    parts.add(literal(true, l.atom()));
                    continue;
                }
                Set<String> own = new LinkedHashSet<>();
                variables(l.atom(), own);
                own.removeAll(positiveVars);
                if (own.isEmpty()) {
                    parts.add(literal(false, l.atom()));
                } else {
                    if (compileNegations) throw new IllegalArgumentException("PDDL export: existential negation cannot be compiled away");
                    requireNegation();
                    requirements.add(":existential-preconditions");
                    parts.add("(not (exists (" + vars(own) + ") " + literal(true, l.atom()) + "))");
                }
            }
            String conjunction = "(and " + String.join(" ", parts) + ")";
            if (positiveVars.isEmpty()) return conjunction;
            if (compileNegations) throw new IllegalArgumentException("PDDL export: existential goals cannot be compiled away");
            requirements.add(":existential-preconditions");
            return "(exists (" + vars(positiveVars) + ") " + conjunction + ")";
        }

        private String vars(Set<String> names) {
            List<String> out = new ArrayList<>();
            for (String v : names) out.add("?" + legal(v) + " - object");
            return String.join(" ", out);
        }

        private void variables(Atom a, Set<String> out) {
            for (Term t : a.args()) if (t instanceof Term.Variable v) out.add(v.name());
        }

        String derivedAxioms() {
            if (vocabulary.rules().isEmpty()) return "";
            requirements.add(":derived-predicates");
            StringBuilder b = new StringBuilder();
            for (Struct clause : vocabulary.rules().clauses()) b.append(axiom(clause));
            return b.toString();
        }

        private String axiom(Struct clause) {
            Struct head = RuleSet.head(clause);
            Map<Var, String> names = new LinkedHashMap<>();
            StringBuilder h = new StringBuilder("(").append(head.getName());
            for (int i = 0; i < head.getArity(); i++) {
                alice.tuprolog.Term arg = head.getArg(i).getTerm();
                if (!(arg instanceof Var v) || names.containsKey(v)) {
                    throw new IllegalArgumentException("PDDL export: rule " + clause
                            + " is not expressible: the head must have distinct variables");
                }
                names.put(v, "?a" + i);
                h.append(' ').append("?a").append(i);
            }
            h.append(')');
            List<String> conjuncts = new ArrayList<>();
            conjunctsOf(RuleSet.body(clause), true, names, conjuncts, clause);
            Set<String> headVars = new LinkedHashSet<>();
            for (int i = 0; i < head.getArity(); i++) headVars.add("?a" + i);
            List<String> extra = new ArrayList<>();
            for (String n : names.values()) if (!headVars.contains(n)) extra.add(n + " - object");
            String body = "(and " + String.join(" ", conjuncts) + ")";
            if (!extra.isEmpty()) {
                requirements.add(":existential-preconditions");
                body = "(exists (" + String.join(" ", extra) + ") " + body + ")";
            }
            return "  (:derived " + h + "\n    " + body + ")\n";
        }

        private void conjunctsOf(alice.tuprolog.Term goal, boolean positive, Map<Var, String> names, List<String> out,
                                 Struct clause) {
            Struct s = (Struct) goal.getTerm();
            String indicator = PrologTerms.indicator(s);
            if (indicator.equals(",/2") && positive) {
                conjunctsOf(s.getArg(0), true, names, out, clause);
                conjunctsOf(s.getArg(1), true, names, out, clause);
                return;
            }
            if ((indicator.equals("\\+/1") || indicator.equals("not/1")) && positive) {
                conjunctsOf(s.getArg(0), false, names, out, clause);
                return;
            }
            if (indicator.equals("true/0") && positive) return;
            boolean expressible = vocabulary.kind(indicator) == Vocabulary.Kind.FLUENT
                    || vocabulary.kind(indicator) == Vocabulary.Kind.DERIVED
                    || indicator.equals("=/2") || indicator.equals("\\=/2");
            if (!expressible) {
                throw new IllegalArgumentException("PDDL export: rule " + clause + " is not expressible as a"
                        + " :derived axiom (uses " + indicator + "; only conjunctions of literals are)");
            }
            List<Term> args = new ArrayList<>();
            for (int i = 0; i < s.getArity(); i++) {
                alice.tuprolog.Term a = s.getArg(i).getTerm();
                if (a instanceof Var v) {
                    String n = names.computeIfAbsent(v, k -> "?v" + names.size());
                    args.add(new Term.TaskSlot(n.substring(1)));
                } else {
                    String c = PrologTerms.constantText(a);
                    if (c == null) throw new IllegalArgumentException("PDDL export: rule " + clause + " has a compound argument");
                    args.add(new Term.Constant(c));
                }
            }
            out.add(literal(positive, new Atom(s.getName(), args)));
        }
    }

    private static List<List<String>> tuples(List<String> objects, int arity) {
        List<List<String>> out = new ArrayList<>();
        out.add(List.of());
        for (int i = 0; i < arity; i++) {
            List<List<String>> next = new ArrayList<>();
            for (List<String> prefix : out) {
                for (String o : objects) {
                    List<String> t = new ArrayList<>(prefix);
                    t.add(o);
                    next.add(t);
                }
            }
            out = next;
        }
        return out;
    }
}
