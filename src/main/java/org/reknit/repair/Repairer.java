package org.reknit.repair;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.reknit.engine.Breakdown;
import org.reknit.engine.Engine;
import org.reknit.engine.Node;
import org.reknit.engine.PlannedStep;
import org.reknit.model.Literal;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;
import org.reknit.model.World;
import org.reknit.script.ScriptRuntime;
import org.reknit.symbolic.GroundAction;
import org.reknit.symbolic.GroundAtom;
import org.reknit.symbolic.OperatorSchema;
import org.reknit.symbolic.PlanResult;
import org.reknit.symbolic.Planner;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.world.WorldOperators;
import org.reknit.world.StateReader;
import org.reknit.world.WorldSnapshot;
import org.reknit.repair.RepairAttempt.Why;
import org.reknit.trace.EventStream;

/**
 * The paper's repair algorithm (Figure 6; the contract, section 6): at a breakdown, read the symbolic state,
 * collect and order the candidate goals, ask the planner for each in turn, and splice the first plan found.
 * Every decision goes on the event stream.
 */
public final class Repairer {
    private final Engine engine;
    private final Planner planner;
    private final RepairOptions options;
    private final World world;
    private final StateReader reader;
    private final WorldOperators operators;
    private final Map<String, OperatorSchema> schemas = new LinkedHashMap<>();
    private final CandidateCollector collector;
    private final GoalGrounder grounder;
    private final Splicer splicer;
    private final EventStream events;
    private final List<RepairAttempt> attempts = new ArrayList<>();
    private int repairsDone;
    /** Repair attempts made before a snapshot this repairer was restored from: numbering goes on after them. */
    private int earlierAttempts;

    public Repairer(Engine engine, Planner planner, RepairOptions options) {
        this(engine, planner, options, List.of());
    }

    /**
     * Goes on from the attempts of an earlier repairer on the same engine (a dialogue that loaded more
     * models): they count towards {@code maxRepairs} and the numbering continues.
     */
    public Repairer(Engine engine, Planner planner, RepairOptions options, List<RepairAttempt> earlier) {
        this.engine = engine;
        this.attempts.addAll(earlier);
        for (RepairAttempt a : earlier) if (a instanceof RepairAttempt.Repaired) repairsDone++;
        this.planner = planner;
        this.options = options;
        this.events = engine.events();
        this.world = mergedWorld(engine.models().models());
        ScriptRuntime runtime = engine.runtime();
        this.reader = world == null ? null : new StateReader(world, runtime, options.maxProbes());
        this.operators = new WorldOperators(engine.models(), world == null ? Set.of() : Set.copyOf(world.derived()));
        for (OperatorSchema s : operators.operators()) schemas.put(s.name(), s);
        this.collector = new CandidateCollector(engine.models(), options.expansionDepth());
        this.grounder = new GoalGrounder(runtime);
        this.splicer = new Splicer(engine.surgery());
    }

    public List<RepairAttempt> attempts() {
        return List.copyOf(attempts);
    }

    /**
     * What a snapshot keeps of the repair bookkeeping: the attempts made (their number goes on) and the repairs
     * done (bounded by maxRepairs). The nesting of a repair is read off the tree's repair steps.
     *
     * @param attempts    repair attempts made, successful or not
     * @param repairsDone repairs that spliced a plan
     */
    public record Progress(int attempts, int repairsDone) { }

    /** @return the attempts and repairs made so far, including those before a restore */
    public Progress progress() {
        return new Progress(earlierAttempts + attempts.size(), repairsDone);
    }

    /**
     * Goes on from a snapshot: before any repair of this repairer, the counts of the run that was snapshot.
     *
     * @param earlier what {@link #progress()} said in that run
     */
    public void resumeFrom(Progress earlier) {
        if (!attempts.isEmpty()) throw new IllegalStateException("this repairer has made repairs already");
        earlierAttempts = earlier.attempts();
        repairsDone = earlier.repairsDone();
    }

    public WorldOperators operators() {
        return operators;
    }

    /** Tries to repair; on success the tree holds the plan and the engine can go on stepping. */
    public RepairAttempt repair(Breakdown b) {
        return repair(b, engine.goal());
    }

    /**
     * As {@link #repair(Breakdown)}, for a breakdown under {@code goal}, one of several top-level goals (a
     * dialogue holds several): the candidates come from that goal and the repair steps spliced before it.
     */
    public RepairAttempt repair(Breakdown b, Node goal) {
        long start = System.nanoTime();
        int number = earlierAttempts + attempts.size() + 1;
        Node broken = b.node();
        int nesting = nesting(broken);
        events.emit(new RepairEvents.RepairStarted(number, b.kind(), broken.ref(), nesting + 1));
        List<GroundAtom> noState = List.of();
        if (!options.enabled()) return fail(number, b, noState, Why.DISABLED, "repair is switched off", List.of(), 0, start);
        if (world == null) return fail(number, b, noState, Why.NO_WORLD,
                "the model has no symbolic layer (<s:world>), so nothing can be planned", List.of(), 0, start);
        if (repairsDone >= options.maxRepairs()) {
            return fail(number, b, noState, Why.TOO_MANY_REPAIRS,
                    "the run already made " + repairsDone + " repairs, the most allowed (maxRepairs)", List.of(), 0, start);
        }
        if (nesting >= options.maxNesting()) {
            return fail(number, b, noState, Why.TOO_DEEP, "the broken step belongs to a repair nested " + nesting
                    + " deep, the most allowed (maxNesting; repair.maxDepth in a scenario)", List.of(), 0, start);
        }
        WorldSnapshot snapshot = reader.read();
        List<GroundAtom> state = List.copyOf(snapshot.state().atoms());
        events.emit(new RepairEvents.StateRead(number, state, snapshot.micros(), snapshot.problems()));
        List<Candidate> candidates = collector.collect(goal, b);
        events.emit(new RepairEvents.CandidatesListed(number, candidates.stream().map(c -> new RepairEvents.CandidateInfo(
                c.kind(), c.task().id(), c.where(), c.condition().toString(), c.distance(), c.broken())).toList()));
        PlanningProblem base = problem(snapshot);
        List<PlannerCall> calls = new ArrayList<>();
        PlannerCall chosen = null;
        int solved = 0;
        for (Candidate c : candidates) {
            if (chosen != null && !options.solveEveryCandidate()) break;
            PlannerCall call = plan(number, c, snapshot, base, broken);
            calls.add(call);
            if (call.usable()) {
                solved++;
                if (chosen == null) chosen = call;
            }
        }
        if (chosen == null) {
            if (candidates.isEmpty()) {
                return fail(number, b, state, Why.NO_CANDIDATE, "no condition in the tree has a symbolic twin to plan for",
                        calls, 0, start);
            }
            return fail(number, b, state, Why.NO_PLAN, "the planner found no plan for any of the " + candidates.size()
                    + " candidates" + boundsHit(calls) + leftOut(), calls, candidates.size(), start);
        }
        List<PlannedStep> steps = steps(chosen.result().plan(), snapshot);
        Splicer.Result r;
        try {
            r = splicer.splice(goal, broken, chosen.candidate(), steps, number, nesting + 1);
        } catch (Splicer.SpliceRefused e) {
            return fail(number, b, state, Why.SPLICE_REFUSED, "the plan for the " + chosen.candidate().kind().label() + " of " + chosen.candidate().where()
                    + " could not be spliced: " + e.getMessage(), calls, candidates.size(), start);
        }
        repairsDone++;
        events.emit(new RepairEvents.Spliced(number, chosen.candidate().kind(), r.target().ref(),
                chosen.result().plan().stream().map(GroundAction::toString).toList(), r.placement(),
                r.superseded().stream().map(Node::ref).toList()));
        RepairAttempt a = new RepairAttempt.Repaired(number, b, state, chosen, r.target(), r.placement(), r.spliced(),
                r.superseded(), candidates.size(), solved, calls, (System.nanoTime() - start) / 1000);
        attempts.add(a);
        return a;
    }

    /**
     * How deep in repairs the broken node is: the deepest repair step at or above it. A node below an abstract
     * repair step came from that step's recipe, so it counts as that repair's, or nesting would be unbounded.
     */
    static int nesting(Node n) {
        int deepest = 0;
        for (Node a = n; a != null; a = a.parent()) deepest = Math.max(deepest, a.repairDepth());
        return deepest;
    }

    private PlannerCall plan(int number, Candidate c, WorldSnapshot snapshot, PlanningProblem base, Node broken) {
        List<Literal> goal;
        try {
            goal = grounder.ground(c, snapshot);
        } catch (GoalGrounder.Unsayable e) {
            PlannerCall call = new PlannerCall(c, List.of(), null, e.getMessage());
            emitCall(number, call);
            return call;
        }
        PlanResult result;
        try {
            result = planner.plan(base.withInitialAndGoal(snapshot.state(), goal), options.bounds());
        } catch (IllegalArgumentException e) {
            PlannerCall call = new PlannerCall(c, goal, null, e.getMessage());
            emitCall(number, call);
            return call;
        }
        PlannerCall call = new PlannerCall(c, goal, result,
                result.found() && result.plan().isEmpty() ? "already holds in the symbolic state; nothing to splice" : null);
        emitCall(number, call);
        return call;
    }

    private void emitCall(int number, PlannerCall call) {
        Candidate c = call.candidate();
        PlanResult r = call.result();
        events.emit(new RepairEvents.PlannerCalled(number, c.kind(), c.task().id(), c.where(), call.goalText(),
                c.distance(), r == null ? null : r.status(),
                r == null ? List.of() : r.plan().stream().map(GroundAction::toString).toList(),
                r == null ? 0 : r.statesGenerated(), r == null ? 0 : r.micros(), call.detail()));
    }

    private List<PlannedStep> steps(List<GroundAction> plan, WorldSnapshot snapshot) {
        List<PlannedStep> steps = new ArrayList<>();
        for (GroundAction a : plan) {
            OperatorSchema schema = schemas.get(a.operator());
            TaskClass task = operators.task(a.operator());
            Map<String, Object> inputs = new LinkedHashMap<>();
            for (int i = 0; i < a.args().size() && i < schema.parameters().size(); i++) {
                String symbol = a.args().get(i);
                inputs.put(schema.parameters().get(i).name(), snapshot.valueOf(symbol));
            }
            steps.add(new PlannedStep(task, inputs, a.toString()));
        }
        return steps;
    }

    /** Which bounds stopped the planner, if any: then "no plan" is not proved. */
    private static String boundsHit(List<PlannerCall> calls) {
        Map<String, Integer> hits = new java.util.TreeMap<>();
        for (PlannerCall c : calls) if (c.bound() != null) hits.merge(c.bound(), 1, Integer::sum);
        if (hits.isEmpty()) return "";
        List<String> parts = new ArrayList<>();
        hits.forEach((bound, n) -> parts.add("its " + bound + " bound for " + n + (n == 1 ? " candidate" : " candidates")));
        return "; it stopped at " + String.join(", ", parts) + ", so a plan may exist (raise the bound: "
                + "--max-plan-length, --max-states, --planner-timeout-ms)";
    }

    /** The tasks with a symbolic twin that are not operators, and why: a plan might have needed them. */
    private String leftOut() {
        List<String> parts = new ArrayList<>();
        operators.excludedWithTwins().forEach((task, why) -> parts.add(task + " (" + why + ")"));
        return parts.isEmpty() ? "" : "; not operators: " + String.join("; ", parts);
    }

    private PlanningProblem problem(WorldSnapshot snapshot) {
        Set<String> fluents = new LinkedHashSet<>();
        for (World.Fluent f : world.fluents()) fluents.add(f.pattern().indicator());
        return new PlanningProblem(snapshot.objectsByType(), operators.operators(), snapshot.state(), List.of(),
                world.rules(), Set.copyOf(world.derived()), fluents);
    }

    private RepairAttempt fail(int number, Breakdown b, List<GroundAtom> state, Why why, String reason,
                               List<PlannerCall> calls, int candidates, long start) {
        events.emit(new RepairEvents.RepairFailed(number, why, reason));
        RepairAttempt a = new RepairAttempt.NotRepaired(number, b, state, why, reason, candidates, calls,
                (System.nanoTime() - start) / 1000);
        attempts.add(a);
        return a;
    }

    /** All {@code <s:world>} declarations of the loaded models as one; null if there is none. */
    public static World mergedWorld(List<TaskModel> models) {
        World merged = null;
        for (TaskModel m : models) {
            World w = m.world();
            if (w == null) continue;
            if (merged == null) {
                merged = w;
                continue;
            }
            List<World.ObjectDecl> objects = new ArrayList<>(merged.objects());
            objects.addAll(w.objects());
            List<World.ObjectGroup> groups = new ArrayList<>(merged.objectGroups());
            groups.addAll(w.objectGroups());
            List<World.Fluent> fluents = new ArrayList<>(merged.fluents());
            fluents.addAll(w.fluents());
            List<String> derived = new ArrayList<>(merged.derived());
            derived.addAll(w.derived());
            merged = new World(objects, groups, fluents, merged.rules() + "\n" + w.rules(), derived, merged.location());
        }
        return merged;
    }
}
