package org.reknit.symbolic;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Term;

/** Test shorthand for the spec's condition syntax: {@code open(?d), not locked(?d)}; Upper case = variable. */
final class Strips {
    private Strips() { }

    static List<Literal> literals(String text) {
        List<Literal> out = new ArrayList<>();
        if (text.isBlank()) return out;
        for (String part : splitTop(text)) {
            String p = part.trim();
            boolean positive = true;
            if (p.startsWith("not ")) {
                positive = false;
                p = p.substring(4).trim();
            }
            out.add(new Literal(positive, atom(p)));
        }
        return out;
    }

    static List<Atom> atoms(String text) {
        return literals(text).stream().map(Literal::atom).toList();
    }

    static Atom atom(String text) {
        int open = text.indexOf('(');
        if (open < 0) return new Atom(text.trim(), List.of());
        String name = text.substring(0, open).trim();
        String inner = text.substring(open + 1, text.lastIndexOf(')'));
        List<Term> args = new ArrayList<>();
        for (String a : inner.split(",")) {
            String s = a.trim();
            if (s.startsWith("?")) args.add(new Term.TaskSlot(s.substring(1)));
            else if (Character.isUpperCase(s.charAt(0)) || s.startsWith("_")) args.add(new Term.Variable(s, null));
            else args.add(new Term.Constant(s));
        }
        return new Atom(name, args);
    }

    static GroundAtom ground(String text) {
        Atom a = atom(text);
        return new GroundAtom(a.predicate(), a.args().stream().map(Object::toString).toList());
    }

    static SymbolicState state(String text) {
        return SymbolicState.of(literals(text).stream()
                .map(l -> new GroundAtom(l.atom().predicate(), l.atom().args().stream().map(Object::toString).toList()))
                .toList());
    }

    /** {@code op("unlock", "d:Door", "locked(?d)", "", "locked(?d)")}: params "name:Type" space separated. */
    static OperatorSchema op(String name, String params, String pre, String add, String del) {
        List<Parameter> ps = new ArrayList<>();
        for (String p : params.trim().split("\\s+")) {
            if (p.isEmpty()) continue;
            String[] nt = p.split(":");
            ps.add(new Parameter(nt[0], nt[1]));
        }
        return new OperatorSchema(name, ps, literals(pre), atoms(add), atoms(del));
    }

    static Map<String, List<String>> objects(String... typeThenObjects) {
        Map<String, List<String>> out = new LinkedHashMap<>();
        for (String spec : typeThenObjects) {
            String[] parts = spec.trim().split("\\s+");
            out.put(parts[0], Arrays.asList(parts).subList(1, parts.length));
        }
        return out;
    }

    private static List<String> splitTop(String text) {
        List<String> parts = new ArrayList<>();
        int depth = 0;
        StringBuilder cur = new StringBuilder();
        for (char c : text.toCharArray()) {
            if (c == '(') depth++;
            if (c == ')') depth--;
            if (c == ',' && depth == 0) {
                parts.add(cur.toString());
                cur.setLength(0);
            } else {
                cur.append(c);
            }
        }
        parts.add(cur.toString());
        return parts;
    }

    static PlanningProblem problem(Map<String, List<String>> objects, List<OperatorSchema> ops, String init, String goal) {
        return new PlanningProblem(objects, ops, state(init), literals(goal), "", Set.of());
    }
}
