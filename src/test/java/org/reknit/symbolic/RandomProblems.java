package org.reknit.symbolic;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Term;

/** Small random STRIPS problems over p/1, q/1, r/2 and s/0, with negative preconditions and goals. */
public final class RandomProblems {
    private RandomProblems() { }

    public static PlanningProblem generate(long seed) {
        Random rnd = new Random(seed);
        int objectCount = 1 + rnd.nextInt(3);
        List<String> objects = new ArrayList<>();
        for (int i = 1; i <= objectCount; i++) objects.add(i == 3 && rnd.nextInt(4) == 0 ? "3" : "o" + i);
        int opCount = 2 + rnd.nextInt(5);
        List<OperatorSchema> ops = new ArrayList<>();
        for (int i = 0; i < opCount; i++) ops.add(operator("op" + i, rnd, objects));
        List<GroundAtom> init = new ArrayList<>();
        for (GroundAtom a : allAtoms(objects)) if (rnd.nextInt(10) < 3) init.add(a);
        List<Literal> goal = new ArrayList<>();
        int goalCount = 1 + rnd.nextInt(3);
        for (int i = 0; i < goalCount; i++) {
            goal.add(new Literal(rnd.nextInt(10) >= 2, randomAtom(rnd, List.of(), objects, true)));
        }
        return new PlanningProblem(Map.of("T", objects), ops, SymbolicState.of(init), goal, "", Set.of(),
                Set.of("p/1", "q/1", "r/2", "s/0"));
    }

    /** The same kind of problem plus derived predicates d/1 and e/0 used in some preconditions and goals. */
    public static PlanningProblem generateWithRules(long seed) {
        PlanningProblem base = generate(seed);
        Random rnd = new Random(seed ^ 0x5DEECE66DL);
        List<OperatorSchema> ops = new ArrayList<>();
        for (OperatorSchema op : base.operators()) {
            List<Literal> pre = new ArrayList<>(op.precondition());
            if (rnd.nextInt(3) == 0) {
                List<String> names = op.parameters().stream().map(Parameter::name).toList();
                Term arg = names.isEmpty() ? new Term.Constant(base.objectsOf("T").get(0))
                        : new Term.TaskSlot(names.get(rnd.nextInt(names.size())));
                pre.add(new Literal(rnd.nextBoolean(), rnd.nextBoolean() ? new Atom("d", List.of(arg)) : new Atom("e", List.of())));
            }
            ops.add(new OperatorSchema(op.name(), op.parameters(), pre, op.addEffects(), op.deleteEffects()));
        }
        List<Literal> goal = new ArrayList<>(base.goal());
        List<String> objects = base.objectsOf("T");
        goal.add(switch (rnd.nextInt(4)) {
            case 0 -> new Literal(true, new Atom("d", List.of(new Term.Constant(objects.get(rnd.nextInt(objects.size()))))));
            case 1 -> new Literal(true, new Atom("d", List.of(new Term.Variable("Z", null))));
            case 2 -> new Literal(false, new Atom("d", List.of(new Term.Variable("Z", null))));
            default -> new Literal(rnd.nextBoolean(), new Atom("e", List.of()));
        });
        String rules = "d(X) :- p(X), \\+ q(X).\n"
                + "d(X) :- r(X, X).\n"
                + "e :- r(X, Y), X \\== Y, d(Y).\n";
        return new PlanningProblem(base.objectsByType(), ops, base.initial(), goal, rules, Set.of("d/1", "e/0"),
                base.declaredFluents());
    }

    private static OperatorSchema operator(String name, Random rnd, List<String> objects) {
        int paramCount = rnd.nextInt(3);
        List<Parameter> params = new ArrayList<>();
        List<String> names = new ArrayList<>();
        for (int i = 0; i < paramCount; i++) {
            params.add(new Parameter("x" + i, "T"));
            names.add("x" + i);
        }
        List<Literal> pre = new ArrayList<>();
        int preCount = rnd.nextInt(4);
        for (int i = 0; i < preCount; i++) pre.add(new Literal(rnd.nextInt(10) >= 3, randomAtom(rnd, names, objects, false)));
        List<Atom> add = new ArrayList<>();
        int addCount = 1 + rnd.nextInt(3);
        for (int i = 0; i < addCount; i++) add.add(randomAtom(rnd, names, objects, false));
        List<Atom> del = new ArrayList<>();
        int delCount = rnd.nextInt(3);
        for (int i = 0; i < delCount; i++) del.add(randomAtom(rnd, names, objects, false));
        return new OperatorSchema(name, params, pre, add, del);
    }

    private static Atom randomAtom(Random rnd, List<String> params, List<String> objects, boolean goal) {
        int which = rnd.nextInt(4);
        String predicate = switch (which) {
            case 0 -> "p";
            case 1 -> "q";
            case 2 -> "r";
            default -> "s";
        };
        int arity = which == 2 ? 2 : which == 3 ? 0 : 1;
        List<Term> args = new ArrayList<>();
        for (int i = 0; i < arity; i++) args.add(randomArg(rnd, params, objects, goal));
        return new Atom(predicate, args);
    }

    private static Term randomArg(Random rnd, List<String> params, List<String> objects, boolean goal) {
        if (goal && rnd.nextInt(5) == 0) return new Term.Variable(rnd.nextBoolean() ? "X" : "Y", null);
        if (!params.isEmpty() && rnd.nextInt(5) != 0) return new Term.TaskSlot(params.get(rnd.nextInt(params.size())));
        return new Term.Constant(objects.get(rnd.nextInt(objects.size())));
    }

    private static List<GroundAtom> allAtoms(List<String> objects) {
        List<GroundAtom> all = new ArrayList<>();
        all.add(GroundAtom.of("s"));
        for (String o : objects) {
            all.add(GroundAtom.of("p", o));
            all.add(GroundAtom.of("q", o));
            for (String o2 : objects) all.add(GroundAtom.of("r", o, o2));
        }
        return all;
    }
}
