package org.reknit.symbolic.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Term;
import org.reknit.symbolic.ClassicProblems;
import org.reknit.symbolic.GroundAction;
import org.reknit.symbolic.GroundAtom;
import org.reknit.symbolic.OperatorSchema;
import org.reknit.symbolic.PlanResult;
import org.reknit.symbolic.PlannerBounds;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.symbolic.PrologStripsPlanner;
import org.reknit.symbolic.SymbolicState;

/**
 * Many worlds of one model, as a repair session's breakdowns or an experiment's trials give them: the states
 * along a shortest logistics3x3 plan (28 states, several hundred ground actions), each asked for the add
 * effects of its next step (a one-step plan), so every call sees a world it has not seen just before and the
 * search is tiny. One warm planner; 5 untimed rounds, then ROUNDS rounds timed call by call; prints the median
 * and the 10th percentile per call, in wall and in this thread's CPU time (which load inflates less), and a
 * checksum of the answers (the same before and after a change).
 * usage: java -cp ... WorldsBenchmark [ROUNDS]
 */
public final class WorldsBenchmark {
    private WorldsBenchmark() { }

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 20;
        PlanningProblem base = ClassicProblems.logistics(3, 3);
        PlannerBounds bounds = new PlannerBounds(60, 3_000_000, 300_000);
        PlanResult whole = new PrologStripsPlanner().plan(base, bounds);
        List<PlanningProblem> worlds = new ArrayList<>();
        SymbolicState state = base.initial();
        for (GroundAction step : whole.plan()) {
            OperatorSchema op = base.operators().stream().filter(o -> o.name().equals(step.operator())).findFirst().orElseThrow();
            Map<String, String> binding = new HashMap<>();
            for (int i = 0; i < op.parameters().size(); i++) binding.put(op.parameters().get(i).name(), step.args().get(i));
            List<GroundAtom> added = ground(op.addEffects(), binding);
            List<Literal> goal = added.stream().map(a -> new Literal(true, new Atom(a.predicate(),
                    a.args().stream().<Term>map(Term.Constant::new).toList()))).toList();
            worlds.add(base.withInitialAndGoal(state, goal));
            state = state.apply(ground(op.deleteEffects(), binding), added);
        }
        PrologStripsPlanner planner = new PrologStripsPlanner();
        for (int r = 0; r < 5; r++) for (PlanningProblem p : worlds) planner.plan(p, bounds);
        java.lang.management.ThreadMXBean cpu = java.lang.management.ManagementFactory.getThreadMXBean();
        long[] times = new long[rounds * worlds.size()];
        long[] cpus = new long[times.length];
        long checksum = 0;
        int n = 0;
        for (int r = 0; r < rounds; r++) {
            for (PlanningProblem p : worlds) {
                long c0 = cpu.getCurrentThreadCpuTime();
                long t0 = System.nanoTime();
                PlanResult result = planner.plan(p, bounds);
                times[n] = System.nanoTime() - t0;
                cpus[n++] = cpu.getCurrentThreadCpuTime() - c0;
                checksum = checksum * 31 + (result.status() + " " + result.plan() + " " + result.statesGenerated()).hashCode();
            }
        }
        Arrays.sort(times);
        Arrays.sort(cpus);
        System.out.printf(Locale.ROOT, "worlds=%d calls=%d median_us=%.1f p10_us=%.1f cpu_median_us=%.1f cpu_p10_us=%.1f"
                + " checksum=%d%n", worlds.size(), n, times[n / 2] / 1e3, times[n / 10] / 1e3, cpus[n / 2] / 1e3,
                cpus[n / 10] / 1e3, checksum);
    }

    private static List<GroundAtom> ground(List<Atom> atoms, Map<String, String> binding) {
        Set<GroundAtom> out = new TreeSet<>();
        for (Atom a : atoms) {
            out.add(new GroundAtom(a.predicate(), a.args().stream().map(t -> t instanceof Term.TaskSlot s
                    ? binding.get(s.slot()) : ((Term.Constant) t).name()).toList()));
        }
        return new ArrayList<>(out);
    }
}
