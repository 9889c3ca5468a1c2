package org.reknit.symbolic;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.reknit.model.Literal;
import org.reknit.model.Term;

/**
 * Variables in an operator's precondition (contract sections 2 and 4: {@code at(robot, R), itemIn(?item, R)}).
 * One that occurs in a positive literal is existential: bound by the state when the operator is applied, and
 * not a parameter of the plan's step. One that occurs only in negative literals reads "no instance holds", as
 * in goals. Both range over the objects of the variable's type, or all objects when it has none.
 */
final class OperatorVariables {
    private OperatorVariables() { }

    /** Every assignment of the existential variables (one empty assignment when there are none), at most {@code limit}. */
    static List<Map<String, String>> bindings(OperatorSchema op, PlanningProblem problem, int limit) {
        Map<String, String> types = new LinkedHashMap<>();
        for (Literal l : op.precondition()) {
            if (!l.positive()) continue;
            for (Term t : l.atom().args()) if (t instanceof Term.Variable v) types.putIfAbsent(v.name(), v.type());
        }
        List<Map<String, String>> out = new ArrayList<>();
        out.add(Map.of());
        for (Map.Entry<String, String> e : types.entrySet()) {
            List<Map<String, String>> next = new ArrayList<>();
            for (Map<String, String> partial : out) {
                for (String object : domain(e.getValue(), problem)) {
                    Map<String, String> m = new HashMap<>(partial);
                    m.put(e.getKey(), object);
                    next.add(m);
                    if (next.size() > limit) {
                        throw new IllegalArgumentException("the variables of " + op.name()
                                + "'s precondition have more than " + limit + " instances");
                    }
                }
            }
            out = next;
        }
        return out;
    }

    /**
     * The ground atoms a precondition literal stands for: one, or for a negative literal whose variables are
     * not existential, every instance of them (each must not hold).
     */
    static List<GroundAtom> instances(Literal l, Map<String, String> binding, Map<String, String> vars,
                                      PlanningProblem problem) {
        List<String> free = new ArrayList<>();
        Map<String, String> types = new HashMap<>();
        for (Term t : l.atom().args()) {
            if (t instanceof Term.Variable v && !vars.containsKey(v.name()) && !free.contains(v.name())) {
                free.add(v.name());
                types.put(v.name(), v.type());
            }
        }
        if (free.isEmpty()) return List.of(GroundAtom.substitute(l.atom(), binding, vars));
        List<Map<String, String>> all = new ArrayList<>();
        all.add(new HashMap<>(vars));
        for (String name : free) {
            List<Map<String, String>> next = new ArrayList<>();
            for (Map<String, String> partial : all) {
                for (String object : domain(types.get(name), problem)) {
                    Map<String, String> m = new HashMap<>(partial);
                    m.put(name, object);
                    next.add(m);
                }
            }
            all = next;
        }
        List<GroundAtom> out = new ArrayList<>();
        for (Map<String, String> m : all) out.add(GroundAtom.substitute(l.atom(), binding, m));
        return out;
    }

    /**
     * The object lists that grounding {@code op} reads, in a fixed order: each parameter's, then each
     * precondition variable's at its first occurrence (all objects for an untyped one).
     */
    static List<List<String>> domains(OperatorSchema op, PlanningProblem problem) {
        List<List<String>> out = new ArrayList<>();
        for (Parameter p : op.parameters()) out.add(problem.objectsOf(p.type()));
        Set<String> seen = new java.util.HashSet<>();
        for (Literal l : op.precondition()) {
            for (Term t : l.atom().args()) {
                if (t instanceof Term.Variable v && seen.add(v.name())) out.add(domain(v.type(), problem));
            }
        }
        return out;
    }

    private static List<String> domain(String type, PlanningProblem problem) {
        if (type != null) return problem.objectsOf(type);
        Set<String> all = new LinkedHashSet<>();
        for (List<String> objects : problem.objectsByType().values()) all.addAll(objects);
        return new ArrayList<>(all);
    }
}
