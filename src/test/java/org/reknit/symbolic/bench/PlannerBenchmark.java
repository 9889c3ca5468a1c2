package org.reknit.symbolic.bench;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.reknit.pddl.PddlExporter;
import org.reknit.symbolic.PlanResult;
import org.reknit.symbolic.PlannerBounds;
import org.reknit.symbolic.ClassicProblems;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.symbolic.Problems;
import org.reknit.symbolic.PrologStripsPlanner;
import org.reknit.symbolic.RandomProblems;

/**
 * Rerunnable planner benchmark (driven by scripts/bench-planner). Modes:
 * {@code warm} prints a TSV of warm in-process medians; {@code cold} plans the door once in this fresh JVM;
 * {@code export DIR} writes PDDL for every benchmark problem (plus positive-only variants for planners
 * without negative preconditions).
 */
public final class PlannerBenchmark {
    private static final PlannerBounds BOUNDS = new PlannerBounds(60, 3_000_000, 300_000);

    private PlannerBenchmark() { }

    public static void main(String[] args) throws IOException {
        String mode = args.length == 0 ? "warm" : args[0];
        switch (mode) {
            case "cold" -> cold();
            case "warm" -> warm(args.length > 1 ? Integer.parseInt(args[1]) : 200);
            case "scale" -> scale(args.length > 1 ? Integer.parseInt(args[1]) : 3);
            case "export" -> export(Path.of(args[1]));
            case "sizes" -> sizes(args);
            case "serve" -> serve();
            case "list" -> System.out.println(String.join(" ", problems().keySet()) + " " + String.join(" ", medium().keySet()));
            case "list-big" -> System.out.println(String.join(" ", BIG));
            default -> throw new IllegalArgumentException("mode: warm [runs] | cold | scale [runs] | export DIR | sizes NAME... | serve");
        }
    }

    static Map<String, PlanningProblem> problems() {
        Map<String, PlanningProblem> out = new LinkedHashMap<>();
        out.put("door", Problems.door());
        out.put("doors2", Problems.doors(2));
        out.put("doors3", Problems.doors(3));
        out.put("blocks3", Problems.blocks(3));
        out.put("blocks4", Problems.blocks(4));
        out.put("blocks5", Problems.blocks(5));
        out.put("rooms", Problems.rooms());
        out.put("derived", Problems.derivedDoor());
        out.put("exists", Problems.existentialDoors());
        PrologStripsPlanner planner = new PrologStripsPlanner();
        int picked = 0;
        for (long seed = 0; picked < 4 && seed < 10_000; seed++) {
            PlanningProblem p = RandomProblems.generate(seed);
            PlanResult r = planner.plan(p, BOUNDS);
            if (r.found() && r.plan().size() >= 3) {
                out.put("random" + seed, p);
                picked++;
            }
        }
        return out;
    }

    /**
     * Problems of 10^3 to 10^5 states (issue 14), measured with both searches. Breadth-first states generated,
     * for scale: doors6 729, doors9 19,683, blocks6 807, blocks8 20,079, gripper6 1,853, gripper8 11,773,
     * ferry5x4 3,293, ferry6x5 46,866, logistics3x3 23,502.
     */
    static Map<String, PlanningProblem> medium() {
        Map<String, PlanningProblem> out = new LinkedHashMap<>();
        for (String name : List.of("doors6", "doors9", "blocks6", "blocks8", "gripper4", "gripper6", "gripper8",
                "ferry3x3", "ferry5x4", "ferry6x5", "logistics2x2", "logistics3x3")) {
            out.put(name, byName(name));
        }
        return out;
    }

    /**
     * Problems of 10^5 to 1.6 x 10^6 states, measured breadth-first once per round (they take minutes in
     * pyperplan): blocks9 112,578, gripper10 68,605, gripper12 376,829, ferry6x6 346,825, logistics3x4
     * 237,853, doors12 531,441, blocks10 675,485, doors13 1,594,323 (and the sizes of the rest in docs/PLANNER.md).
     */
    static final List<String> BIG = List.of("blocks9", "gripper10", "logistics3x4", "ferry6x6", "gripper12",
            "doors12", "blocks10", "ferry7x6", "logistics4x4", "doors13");

    /** Candidate sizes: one breadth-first call each, with its states and time (to choose the benchmark's sizes). */
    private static void sizes(String[] args) {
        PrologStripsPlanner planner = new PrologStripsPlanner();
        PlannerBounds bounds = new PlannerBounds(60, 3_000_000, 300_000);
        for (int i = 1; i < args.length; i++) {
            String name = args[i];
            PlanningProblem p = byName(name);
            long t0 = System.nanoTime();
            PlanResult r = planner.plan(p, bounds);
            System.out.printf(Locale.ROOT, "%s\t%s\t%d\t%d\t%.1f ms%n", name, r.status(), r.found() ? r.plan().size() : -1,
                    r.statesGenerated(), (System.nanoTime() - t0) / 1e6);
        }
    }

    /** A problem by its benchmark name: doorsN, blocksN, gripperN, ferryLxC, logisticsCxP, or one of {@link #problems()}. */
    static PlanningProblem byName(String name) {
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("([a-z]+)(\\d+)(?:x(\\d+))?").matcher(name);
        if (m.matches()) {
            int a = Integer.parseInt(m.group(2));
            int b = m.group(3) == null ? 0 : Integer.parseInt(m.group(3));
            switch (m.group(1)) {
                case "doors": return Problems.doors(a);
                case "blocks": return Problems.blocks(a);
                case "gripper": return ClassicProblems.gripper(a);
                case "ferry": return ClassicProblems.ferry(a, b);
                case "logistics": return ClassicProblems.logistics(a, b);
                default: break;
            }
        }
        PlanningProblem p = problems().get(name);
        if (p == null) throw new IllegalArgumentException("unknown problem " + name);
        return p;
    }

    /**
     * Reads lines {@code PROBLEM STRATEGY MAX_RUNS BUDGET_MS} on standard input and answers each with one TSV
     * line (after warm-up calls): {@code problem strategy status length states median_us min_us runs search_median_us search_cpu_median_us}
     * (search: {@link PrologStripsPlanner#lastSearchNanos()} and {@link PrologStripsPlanner#lastSearchCpuNanos()}), warm (one call first, not
     * timed). scripts/bench-planner-compare.py drives it, so that Reknit and the external planners take
     * turns on each problem at the same load.
     */
    private static void serve() throws IOException {
        Map<String, PlanningProblem> known = new LinkedHashMap<>(problems());
        known.putAll(medium());
        Map<org.reknit.symbolic.SearchStrategy, PrologStripsPlanner> planners = new java.util.EnumMap<>(
                org.reknit.symbolic.SearchStrategy.class);
        java.io.BufferedReader in = new java.io.BufferedReader(new java.io.InputStreamReader(System.in,
                java.nio.charset.StandardCharsets.UTF_8));
        for (org.reknit.symbolic.SearchStrategy strategy : org.reknit.symbolic.SearchStrategy.values()) {
            warmUp(planners.computeIfAbsent(strategy, PrologStripsPlanner::new), problems());
        }
        System.out.println("ready");
        System.out.flush();
        for (String line = in.readLine(); line != null; line = in.readLine()) {
            String[] f = line.trim().split("\\s+");
            if (f.length < 4) continue;
            PlanningProblem p = known.computeIfAbsent(f[0], PlannerBenchmark::byName);
            org.reknit.symbolic.SearchStrategy strategy = org.reknit.symbolic.SearchStrategy.valueOf(f[1]);
            PrologStripsPlanner planner = planners.computeIfAbsent(strategy, PrologStripsPlanner::new);
            int maxRuns = Integer.parseInt(f[2]);
            long budget = System.nanoTime() + Long.parseLong(f[3]) * 1_000_000L;
            // warm as a long-running repair process is: up to 100 untimed calls within 1 s (at least one)
            PlanResult last = planner.plan(p, BOUNDS);
            long warm = System.nanoTime() + 1_000_000_000L;
            for (int i = 1; i < 100 && System.nanoTime() < warm; i++) last = planner.plan(p, BOUNDS);
            List<Long> times = new ArrayList<>();
            List<Long> searches = new ArrayList<>();
            List<Long> cpus = new ArrayList<>();
            while (times.size() < maxRuns && (times.isEmpty() || System.nanoTime() < budget)) {
                long t0 = System.nanoTime();
                last = planner.plan(p, BOUNDS);
                times.add((System.nanoTime() - t0) / 1_000);
                searches.add(planner.lastSearchNanos() / 1_000);
                cpus.add(planner.lastSearchCpuNanos() / 1_000);
            }
            long[] sorted = times.stream().mapToLong(Long::longValue).sorted().toArray();
            long[] search = searches.stream().mapToLong(Long::longValue).sorted().toArray();
            long[] cpu = cpus.stream().mapToLong(Long::longValue).sorted().toArray();
            System.out.printf(Locale.ROOT, "%s\t%s\t%s\t%d\t%d\t%d\t%d\t%d\t%d\t%d%n", f[0], strategy, last.status(),
                    last.found() ? last.plan().size() : -1, last.statesGenerated(), sorted[sorted.length / 2], sorted[0],
                    sorted.length, search[search.length / 2], cpu[cpu.length / 2]);
            System.out.flush();
        }
    }

    /**
     * The JIT's share: a fresh JVM plans the door in about 1.5 ms, after 100 calls in 0.2 ms, after some
     * thousands of calls in 0.03-0.05 ms (search CPU, quiet machine). A repair process is warm after its first
     * breakdowns; measuring the first problem after 100 calls measured the JIT, not the planner. So the
     * planner first plans the small problems in turn, WARM_UP_CALLS calls (or WARM_UP_SECONDS) in all.
     */
    static final int WARM_UP_CALLS = 4_000;
    static final int WARM_UP_SECONDS = 40;

    private static void warmUp(PrologStripsPlanner planner, Map<String, PlanningProblem> problems) {
        long until = System.nanoTime() + WARM_UP_SECONDS * 1_000_000_000L;
        List<PlanningProblem> all = new ArrayList<>(problems.values());
        for (int i = 0; i < WARM_UP_CALLS && System.nanoTime() < until; i++) planner.plan(all.get(i % all.size()), BOUNDS);
    }

    private static void cold() {
        long start = System.nanoTime();
        PrologStripsPlanner planner = new PrologStripsPlanner();
        long built = System.nanoTime();
        PlanResult r = planner.plan(Problems.door(), BOUNDS);
        long done = System.nanoTime();
        PlanResult second = planner.plan(Problems.doors(2), BOUNDS);
        long secondDone = System.nanoTime();
        System.out.printf(Locale.ROOT, "cold\tjvm_uptime_ms=%d\tnew_planner_ms=%.1f\tfirst_plan_ms=%.1f\ttotal_ms=%.1f"
                        + "\tnext_plan_doors2_ms=%.1f\t%s%n",
                ManagementFactory.getRuntimeMXBean().getUptime(), (built - start) / 1e6, (done - built) / 1e6,
                (done - start) / 1e6, (secondDone - done) / 1e6, r.plan() + " " + second.plan().size());
    }

    private static void warm(int doorRuns) {
        PrologStripsPlanner planner = new PrologStripsPlanner();
        System.out.println("problem\tstatus\tlength\tstates\tmedian_us\tmin_us\truns");
        for (Map.Entry<String, PlanningProblem> e : problems().entrySet()) {
            PlanningProblem p = e.getValue();
            PlanResult last = planner.plan(p, BOUNDS);
            long budget = System.nanoTime() + 4_000_000_000L;
            for (int i = 0; i < 30 && System.nanoTime() < budget; i++) planner.plan(p, BOUNDS);
            int runs = e.getKey().equals("door") ? doorRuns : 200;
            List<Long> times = new ArrayList<>();
            budget = System.nanoTime() + 10_000_000_000L;
            for (int i = 0; i < runs && (times.size() < 5 || System.nanoTime() < budget); i++) {
                long t0 = System.nanoTime();
                last = planner.plan(p, BOUNDS);
                times.add((System.nanoTime() - t0) / 1_000);
            }
            long[] sorted = times.stream().mapToLong(Long::longValue).toArray();
            Arrays.sort(sorted);
            System.out.printf(Locale.ROOT, "%s\t%s\t%d\t%d\t%d\t%d\t%d%n", e.getKey(), last.status(),
                    last.found() ? last.plan().size() : -1, last.statesGenerated(), sorted[sorted.length / 2],
                    sorted[0], sorted.length);
        }
    }

    /**
     * The cost per generated state as the search grows, breadth-first: doorsN has 3^N states (each door
     * locked, closed or open), all generated before the goal (every door open) is met, so N = 4..13 spans 81
     * to 1.6 million states; then the other families at their benchmark sizes. Median of {@code runs} warm
     * calls up to 10^5 states, one call above (after one untimed call each).
     */
    private static void scale(int runs) {
        PrologStripsPlanner planner = new PrologStripsPlanner();
        System.out.println("problem\tstatus\tlength\tstates\tmedian_ms\tus_per_state\tsearch_cpu_us_per_state\truns");
        List<String> names = new ArrayList<>();
        for (int n = 4; n <= 13; n++) names.add("doors" + n);
        for (String name : List.of("blocks6", "blocks8", "blocks9", "blocks10", "gripper6", "gripper8", "gripper10",
                "gripper12", "ferry5x4", "ferry6x5", "ferry6x6", "ferry7x6", "logistics2x2", "logistics3x3",
                "logistics3x4", "logistics4x4")) {
            names.add(name);
        }
        for (String name : names) {
            PlanningProblem p = byName(name);
            PlanResult last = planner.plan(p, BOUNDS);
            int n = last.statesGenerated() > 100_000 ? 1 : runs;
            List<Long> times = new ArrayList<>();
            List<Long> cpus = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                long t0 = System.nanoTime();
                last = planner.plan(p, BOUNDS);
                times.add((System.nanoTime() - t0) / 1_000);
                cpus.add(planner.lastSearchCpuNanos() / 1_000);
            }
            long[] sorted = times.stream().mapToLong(Long::longValue).sorted().toArray();
            long median = sorted[sorted.length / 2];
            long cpu = cpus.stream().mapToLong(Long::longValue).sorted().toArray()[cpus.size() / 2];
            System.out.printf(Locale.ROOT, "%s\t%s\t%d\t%d\t%.1f\t%.2f\t%.2f\t%d%n", name, last.status(),
                    last.found() ? last.plan().size() : -1, last.statesGenerated(), median / 1e3,
                    (double) median / last.statesGenerated(), (double) cpu / last.statesGenerated(), sorted.length);
            System.out.flush();
        }
    }

    private static void export(Path dir) throws IOException {
        Files.createDirectories(dir);
        PddlExporter full = new PddlExporter();
        PddlExporter positive = PddlExporter.positiveOnly();
        Map<String, PlanningProblem> all = new LinkedHashMap<>(problems());
        all.putAll(medium());
        for (String name : BIG) all.put(name, byName(name));
        for (Map.Entry<String, PlanningProblem> e : all.entrySet()) {
            String name = e.getKey();
            Files.writeString(dir.resolve(name + "-domain.pddl"), full.domain(e.getValue()));
            Files.writeString(dir.resolve(name + "-problem.pddl"), full.problem(e.getValue()));
            try {
                String d = positive.domain(e.getValue());
                String p = positive.problem(e.getValue());
                Files.writeString(dir.resolve(name + "-pos-domain.pddl"), d);
                Files.writeString(dir.resolve(name + "-pos-problem.pddl"), p);
            } catch (IllegalArgumentException notPositive) {
                Files.writeString(dir.resolve(name + "-pos.skipped"), notPositive.getMessage() + "\n");
            }
        }
    }
}
