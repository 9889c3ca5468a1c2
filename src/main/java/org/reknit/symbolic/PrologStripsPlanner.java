package org.reknit.symbolic;

import alice.tuprolog.Int;
import alice.tuprolog.InvalidLibraryException;
import alice.tuprolog.InvalidTheoryException;
import alice.tuprolog.Prolog;
import alice.tuprolog.SolveInfo;
import alice.tuprolog.Struct;
import alice.tuprolog.Term;
import alice.tuprolog.Theory;
import alice.tuprolog.Var;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import org.reknit.symbolic.PlanResult.Status;

/**
 * Forward STRIPS planner written in Prolog ({@code strips-search.pl}) on tuProlog, with its hot loops in
 * {@link StripsSearchLibrary}: breadth-first by default, or A* with h_max ({@link SearchStrategy}); both return
 * a shortest plan, deterministically (operators in problem order, parameters in object order). Before
 * searching it drops operators irrelevant to the goal, grounds the rest and answers NO_PLAN at once when the
 * goal is unreachable under the delete relaxation. Every plan is checked by {@link PlanValidator} before it is
 * returned.
 *
 * <p>An instance owns one warm tuProlog engine and is not for concurrent use: calls on one instance are
 * serialised; use one instance per thread for parallel planning.
 */
public final class PrologStripsPlanner implements Planner {
    static final String THEORY_RESOURCE = "strips-search.pl";

    private Prolog engine;
    private final StripsSearchLibrary library = new StripsSearchLibrary();
    private final Object haltLock = new Object();
    private long searchId;
    private long haltable = -1;

    /** A breadth-first planner (the default search). */
    public PrologStripsPlanner() {
        this(SearchStrategy.BREADTH_FIRST);
    }

    public PrologStripsPlanner(SearchStrategy strategy) {
        library.strategy(java.util.Objects.requireNonNull(strategy, "strategy"));
        engine = freshEngine();
    }

    private Prolog freshEngine() {
        Prolog fresh = PrologSandbox.newEngine();
        try {
            fresh.loadLibrary(library);
            fresh.setTheory(new Theory(baseTheoryText()));
        } catch (InvalidLibraryException | InvalidTheoryException e) {
            throw new IllegalStateException("cannot load the planner theory " + THEORY_RESOURCE + ": " + e, e);
        }
        for (Installed group : List.of(ruleClauses, preconditionClauses, goalClauses)) group.forget();
        return fresh;
    }

    /**
     * Plans a built-in one-door problem, so that class loading and tuProlog's first solve (about 1 s in a
     * fresh JVM) are paid now rather than at the first breakdown. Returns this planner.
     */
    private static final PlannerBounds WARM_UP_BOUNDS = new PlannerBounds(8, 20_000, 30_000);

    public PrologStripsPlanner warmUp() {
        org.reknit.model.Term d = new org.reknit.model.Term.TaskSlot("d");
        org.reknit.model.Atom locked = new org.reknit.model.Atom("locked", List.of(d));
        org.reknit.model.Atom open = new org.reknit.model.Atom("open", List.of(d));
        List<OperatorSchema> ops = List.of(
                new OperatorSchema("unlock", List.of(new Parameter("d", "Door")),
                        List.of(new org.reknit.model.Literal(true, locked)), List.of(), List.of(locked)),
                new OperatorSchema("open", List.of(new Parameter("d", "Door")),
                        List.of(new org.reknit.model.Literal(false, locked), new org.reknit.model.Literal(false, open)),
                        List.of(open), List.of()));
        org.reknit.model.Atom goal = new org.reknit.model.Atom("open",
                List.of(new org.reknit.model.Term.Constant("door1")));
        PlanResult r = plan(new PlanningProblem(java.util.Map.of("Door", List.of("door1")), ops,
                SymbolicState.of(GroundAtom.of("locked", "door1")), List.of(new org.reknit.model.Literal(true, goal)),
                "", Set.of()), WARM_UP_BOUNDS);
        // A warm-up only loads and exercises the code: on a machine busy enough to stop it by the clock it has
        // still done its work, and the run must not fail for it. A wrong answer is a defect, though.
        if (r.status() == PlanResult.Status.LIMIT_TIME) return this;
        if (!r.found() || r.plan().size() != 2) throw new IllegalStateException("planner warm-up failed: " + r);
        return this;
    }

    static String baseTheoryText() {
        try (InputStream in = PrologStripsPlanner.class.getResourceAsStream(THEORY_RESOURCE)) {
            if (in == null) throw new IllegalStateException("missing resource " + THEORY_RESOURCE);
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new IllegalStateException("cannot read " + THEORY_RESOURCE, e);
        }
    }

    /**
     * @throws IllegalArgumentException when the problem is malformed (unknown predicate, bad rule, a derived
     *         predicate in an effect, a parameter that is not declared, ...)
     */
    @Override
    public synchronized PlanResult plan(PlanningProblem problem, PlannerBounds bounds) {
        long start = System.nanoTime();
        lastSearchNanos = 0;
        lastSearchCpuNanos = 0;
        PlanningWorld world = this.world;
        if (world == null || !world.isWorldOf(problem)) {
            world = PlanningWorld.of(problem, groundings); // checks the world; throws before anything is kept
            this.world = world;
        }
        Vocabulary vocabulary = world.vocabulary();
        vocabulary.checkGoal(problem.goal());
        RelevanceFilter.Relevant relevant = world.relevant(problem.goal());
        GroundTask task = world.task(problem, relevant);
        String unreachable = world.relaxed(task).unreachableGoal(problem, vocabulary);
        if (unreachable != null) {
            return new PlanResult(Status.NO_PLAN, List.of(), 0, micros(start), "relaxed reachability: " + unreachable);
        }
        int atLeast = world.relaxed(task).planLengthLowerBound(problem.goal(), vocabulary);
        if (atLeast > bounds.maxPlanLength()) {
            return new PlanResult(Status.LIMIT_LENGTH, List.of(), 0, micros(start), "every plan has at least " + atLeast
                    + " steps (relaxed planning graph and unique-achiever landmarks), more than the bound "
                    + bounds.maxPlanLength());
        }
        if (!PrologSandbox.intact(engine, library.getName())) engine = freshEngine();
        install(ruleClauses, world, world::ruleClauses);
        install(preconditionClauses, task, () -> ProblemTheory.derivedPreconditions(vocabulary, task));
        install(goalClauses, null, () -> ProblemTheory.goal(problem.goal(), vocabulary, task));
        long deadline = start + TimeUnit.MILLISECONDS.toNanos(bounds.timeoutMillis());
        library.begin(task, task.fluentGoal(problem.goal(), vocabulary), task.positiveGroundFluents(problem.goal(), vocabulary),
                bounds);
        long id = ++searchId;
        synchronized (haltLock) {
            haltable = id;
        }
        ScheduledFuture<?> watchdog = PlannerClock.WATCHDOG.schedule(() -> {
            // a halt that arrives after this search ended must not hit the next one
            synchronized (haltLock) {
                if (haltable != id) return;
                library.stopForTime();
                engine.solveHalt();
            }
        }, Math.max(0, deadline - System.nanoTime()), TimeUnit.NANOSECONDS);
        try {
            Var result = new Var("Result");
            SolveInfo info;
            long searchStart = System.nanoTime();
            long cpuStart = CPU.getCurrentThreadCpuTime();
            try {
                info = engine.solve(new Struct("plan", new Int(bounds.maxPlanLength()), result));
                lastSearchNanos = System.nanoTime() - searchStart;
                lastSearchCpuNanos = CPU.getCurrentThreadCpuTime() - cpuStart;
            } catch (StackOverflowError e) {
                engine = freshEngine(); // what the overflow left half-done is not worth trusting
                throw new IllegalArgumentException("the rules nest terms or calls deeper than the stack allows");
            }
            synchronized (haltLock) {
                haltable = -1;
            }
            watchdog.cancel(false);
            return interpret(info, result, problem, vocabulary, task, bounds, start);
        } finally {
            synchronized (haltLock) {
                haltable = -1;
            }
            watchdog.cancel(false);
            library.end();
        }
    }

    private PlanResult interpret(SolveInfo info, Var result, PlanningProblem problem, Vocabulary vocabulary, GroundTask task,
                                 PlannerBounds bounds, long start) {
        int states = library.statesGenerated();
        StripsSearchLibrary.Stop stop = library.stopReason();
        if (!info.isSuccess()) {
            if (stop == StripsSearchLibrary.Stop.TIME) {
                return new PlanResult(Status.LIMIT_TIME, List.of(), states, micros(start), "timed out");
            }
            throw new IllegalStateException("the Prolog search failed unexpectedly (" + task.operators().size()
                    + " ground actions)");
        }
        Term outcome;
        try {
            outcome = info.getTerm(result.getName());
        } catch (alice.tuprolog.NoSolutionException | alice.tuprolog.UnknownVarException e) {
            throw new IllegalStateException("search result missing", e);
        }
        Struct s = (Struct) outcome.getTerm();
        switch (s.getName() + "/" + s.getArity()) {
            case "found/1" -> {
                int handle = ((alice.tuprolog.Number) s.getArg(0).getTerm()).intValue();
                List<GroundAction> plan = library.planTo(handle);
                PlanValidator.Validation check;
                try {
                    check = PlanValidator.validate(problem, plan, vocabulary, bounds.timeoutMillis());
                } catch (RuleEvaluator.Undecided e) {
                    if (!e.timedOut()) throw new IllegalArgumentException("the plan found could not be checked: " + e.getMessage(), e);
                    return new PlanResult(Status.LIMIT_TIME, List.of(), states, micros(start),
                            "a plan was found but could not be checked in time: " + e.getMessage());
                }
                if (!check.ok()) {
                    throw new IllegalStateException("planner produced an invalid plan " + plan + ": " + check.message());
                }
                return new PlanResult(Status.FOUND, plan, states, micros(start), "");
            }
            case "exhausted/0" -> {
                return new PlanResult(Status.NO_PLAN, List.of(), states, micros(start),
                        "search space exhausted (" + states + " states)");
            }
            case "length_limit/0" -> {
                return new PlanResult(Status.LIMIT_LENGTH, List.of(), states, micros(start),
                        "no plan of length <= " + bounds.maxPlanLength() + " and the space is not exhausted");
            }
            case "stopped/0" -> {
                if (stop == StripsSearchLibrary.Stop.STATES) {
                    return new PlanResult(Status.LIMIT_STATES, List.of(), states, micros(start),
                            "state bound reached");
                }
                return new PlanResult(Status.LIMIT_TIME, List.of(), states, micros(start), "timed out");
            }
            case "error/1" -> throw new IllegalArgumentException("error while evaluating the problem's conditions or rules: "
                    + s.getArg(0).getTerm());
            default -> throw new IllegalStateException("unexpected search outcome " + outcome);
        }
    }

    /**
     * Clauses added for problems, in three groups that change at different rates: the world's rules,
     * the task's {@code derived_pre/2} and the goal's {@code goal/1}. Their predicates are disjoint.
     */
    private static final class Installed {
        List<String> indicators = List.of();
        Object source;
        List<String> text = List.of();

        /** The engine these clauses were in is gone. */
        void forget() {
            indicators = List.of();
            source = null;
            text = List.of();
        }
    }

    private final Installed ruleClauses = new Installed();
    private final Installed preconditionClauses = new Installed();
    private final Installed goalClauses = new Installed();
    private PlanningWorld world;
    /** Operator groundings kept across worlds (see {@link GroundTask.Groundings}: keyed on what they depend on). */
    private final GroundTask.Groundings groundings = new GroundTask.Groundings();

    /**
     * Replaces a group's clauses, unless they come from the same source object (world or task) or read
     * the same; the base theory and the other groups stay loaded.
     */
    private void install(Installed group, Object source, java.util.function.Supplier<ProblemTheory> make) {
        if (source != null && source == group.source) return;
        ProblemTheory theory = make.get();
        List<String> text = theory.clauses().stream().map(Struct::toString).toList();
        if (text.equals(group.text) && group.source != FAILED) { // the repair loop often asks the same goal again
            group.source = source;
            return;
        }
        for (String indicator : group.indicators) {
            int slash = indicator.lastIndexOf('/');
            engine.getTheoryManager().abolish(new Struct("/", new Struct(indicator.substring(0, slash)),
                    new Int(Integer.parseInt(indicator.substring(slash + 1)))));
        }
        // recorded first, so that a failure half-way leaves nothing the next call would not abolish
        group.indicators = new ArrayList<>(theory.indicators());
        group.text = List.of();
        group.source = FAILED;
        for (Struct clause : theory.clauses()) engine.getTheoryManager().assertZ(clause, true, null, false);
        group.text = text;
        group.source = source;
    }

    private static final Object FAILED = new Object();

    private static long micros(long startNanos) {
        return (System.nanoTime() - startNanos) / 1_000;
    }

    private static final java.lang.management.ThreadMXBean CPU = java.lang.management.ManagementFactory.getThreadMXBean();
    private long lastSearchNanos;
    private long lastSearchCpuNanos;

    /**
     * The CPU time of this thread in the last call's search (tuProlog solves on the calling thread): what
     * pyperplan and Fast Downward report as their search time, and what a loaded machine does not inflate.
     */
    public synchronized long lastSearchCpuNanos() {
        return lastSearchCpuNanos;
    }

    /**
     * How long the last call's search took (the Prolog solve: expansion, goal tests, bounds), without the
     * checks, grounding and validation around it; what benchmarks compare with other planners' search time.
     */
    public synchronized long lastSearchNanos() {
        return lastSearchNanos;
    }

    /** The engine (for {@link PrologAudit}). */
    synchronized Prolog engine() {
        return engine;
    }

    /** How many operator schemas this planner has grounded (groundings found in its cache are not counted). */
    synchronized long schemasGrounded() {
        return groundings.built();
    }

    /** Indicators currently added for a problem (for tests that check cleanup). */
    Set<String> installedPredicates() {
        Set<String> all = new java.util.LinkedHashSet<>(ruleClauses.indicators);
        all.addAll(preconditionClauses.indicators);
        all.addAll(goalClauses.indicators);
        return Set.copyOf(all);
    }
}
