package org.reknit.symbolic.bench;

import java.util.ArrayList;
import java.util.Arrays;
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
import org.reknit.symbolic.PlanResult;
import org.reknit.symbolic.PlannerBounds;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.symbolic.PrologStripsPlanner;
import org.reknit.symbolic.SymbolicState;

/**
 * The repair loop's pattern: many goals in a row on one world ({@code base.withInitialAndGoal(state, goal)}),
 * one warm planner. Prints, per world, the median and minimum per call and a checksum of all answers
 * (status, plan, states generated), so that runs before and after a change can be compared.
 * usage: SameWorldBenchmark [ROUNDS]
 */
public final class SameWorldBenchmark {
    private static final PlannerBounds BOUNDS = new PlannerBounds(700, 2_000_000, 60_000);

    private SameWorldBenchmark() { }

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 5;
        System.out.println("world\tground_ops\tgoals\tcalls\tmedian_ms\tmin_ms\tchecksum");
        run("chain50", chain(50), pairGoals(10), rounds);
        run("chain600", chain(600), pairGoals(10), rounds);
        run("step24", steps(24), stepGoals(10), rounds);
    }

    /** Facts f0..fN (0-ary), operators setK: pre f(K-1), add fK; f0 true. N ground operators. */
    static PlanningProblem chain(int n) {
        List<OperatorSchema> ops = new ArrayList<>();
        for (int k = 1; k <= n; k++) {
            ops.add(new OperatorSchema("set" + k, List.of(), List.of(new Literal(true, atom("f" + (k - 1)))),
                    List.of(atom("f" + k)), List.of()));
        }
        return new PlanningProblem(Map.of(), ops, SymbolicState.of(GroundAtom.of("f0")), List.of(), "", Set.of(),
                Set.of());
    }

    /** Objects n0..n(N-1); step(?a,?b): pre f(?a), next(?a,?b), add f(?b): N*N ground operators, N-1 reachable. */
    static PlanningProblem steps(int n) {
        List<String> objects = new ArrayList<>();
        for (int i = 0; i < n; i++) objects.add("n" + i);
        Term a = new Term.TaskSlot("a");
        Term b = new Term.TaskSlot("b");
        OperatorSchema step = new OperatorSchema("step", List.of(new Parameter("a", "N"), new Parameter("b", "N")),
                List.of(new Literal(true, new Atom("f", List.of(a))), new Literal(true, new Atom("next", List.of(a, b)))),
                List.of(new Atom("f", List.of(b))), List.of());
        List<GroundAtom> init = new ArrayList<>();
        init.add(GroundAtom.of("f", "n0"));
        for (int i = 0; i + 1 < n; i++) init.add(GroundAtom.of("next", "n" + i, "n" + (i + 1)));
        return new PlanningProblem(Map.of("N", objects), List.of(step), SymbolicState.of(init), List.of(), "",
                Set.of(), Set.of());
    }

    /** The d*d goals {fX, fY} for X, Y in 1..d: short plans (at most d steps), as repair goals are. */
    static List<List<Literal>> pairGoals(int d) {
        List<List<Literal>> out = new ArrayList<>();
        for (int x = 1; x <= d; x++) {
            for (int y = 1; y <= d; y++) out.add(List.of(new Literal(true, atom("f" + x)), new Literal(true, atom("f" + y))));
        }
        return out;
    }

    /** The 100 goals {f(nX), f(nY)} for X, Y in 1..10 (at most 10 steps). */
    static List<List<Literal>> stepGoals(int d) {
        List<List<Literal>> out = new ArrayList<>();
        for (int x = 1; x <= d; x++) {
            for (int y = 1; y <= d; y++) {
                out.add(List.of(new Literal(true, new Atom("f", List.of(new Term.Constant("n" + x)))),
                        new Literal(true, new Atom("f", List.of(new Term.Constant("n" + y))))));
            }
        }
        return out;
    }

    private static Atom atom(String name) {
        return new Atom(name, List.of());
    }

    private static void run(String name, PlanningProblem base, List<List<Literal>> goals, int rounds) {
        PrologStripsPlanner planner = new PrologStripsPlanner();
        long checksum = 0;
        for (int warm = 0; warm < 3; warm++) {
            for (List<Literal> g : goals) planner.plan(base.withInitialAndGoal(base.initial(), g), BOUNDS);
        }
        long[] nanos = new long[rounds * goals.size()];
        int n = 0;
        for (int r = 0; r < rounds; r++) {
            for (List<Literal> g : goals) {
                PlanningProblem p = base.withInitialAndGoal(base.initial(), g);
                long t0 = System.nanoTime();
                PlanResult result = planner.plan(p, BOUNDS);
                nanos[n++] = System.nanoTime() - t0;
                if (r == 0) {
                    checksum = checksum * 31 + (result.status() + " " + result.plan() + " " + result.statesGenerated()).hashCode();
                }
            }
        }
        Arrays.sort(nanos);
        int groundOps = base.operators().stream().mapToInt(op -> {
            int c = 1;
            for (Parameter p : op.parameters()) c *= base.objectsOf(p.type()).size();
            return c;
        }).sum();
        System.out.printf(Locale.ROOT, "%s\t%d\t%d\t%d\t%.3f\t%.3f\t%016x%n", name, groundOps, goals.size(), nanos.length,
                nanos[nanos.length / 2] / 1e6, nanos[0] / 1e6, checksum);
    }
}
