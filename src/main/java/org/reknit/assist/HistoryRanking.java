package org.reknit.assist;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.reknit.model.Condition;
import org.reknit.model.Literal;
import org.reknit.model.ModelSet;
import org.reknit.model.SymbolicCondition;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;
import org.reknit.model.World;
import org.reknit.symbolic.GroundAtom;
import org.reknit.symbolic.PlanResult;
import org.reknit.symbolic.Planner;
import org.reknit.symbolic.PlannerBounds;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.symbolic.SymbolicState;
import org.reknit.world.WorldOperators;

/**
 * {@code reknit assist --history}: for each unrepaired breakdown of a journal, which one addition to the
 * model would have repaired it: one proposed twin (on the broken condition, it is a new candidate goal; on a
 * task's condition, it may make the task an operator), or the twins that make a task an operator. Each is
 * tried by asking the planner again, from the state the journal recorded, for the candidates recorded there
 * (and the new one), with the operators the changed model has. Ranked by how many breakdowns each repairs.
 */
public final class HistoryRanking {
    /** One addition and the breakdowns it would have repaired, with the plan found for each. */
    public record Suggestion(String change, List<String> twins, int repairs, List<Evidence> evidence) {
        public Suggestion {
            twins = List.copyOf(twins);
            evidence = List.copyOf(evidence);
        }
    }

    public record Evidence(String scenario, String kind, String task, String node, String goal, List<String> plan) {
        public Evidence {
            plan = List.copyOf(plan);
        }
    }

    /** The journal's figures and the ranked suggestions; {@code unexplained} are breakdowns no single addition repairs. */
    public record Report(int breakdowns, int unrepaired, int considered, List<Suggestion> suggestions, List<String> unexplained,
                         List<String> skipped) {
        public Report {
            suggestions = List.copyOf(suggestions);
            unexplained = List.copyOf(unexplained);
            skipped = List.copyOf(skipped);
        }
    }

    private record Hypothesis(String change, Map<Condition, List<Literal>> twins) { }

    private static final Set<String> PLANNABLE = Set.of("no_candidate", "no_plan", "no_world");

    private final ModelSet models;
    private final World world;
    private final Planner planner;
    private final PlannerBounds bounds;

    public HistoryRanking(ModelSet models, World world, Planner planner, PlannerBounds bounds) {
        this.models = models;
        this.world = world;
        this.planner = planner;
        this.bounds = bounds;
    }

    public Report rank(List<JournalEntry> journal, TwinProposals proposals, Coverage.Report coverage) {
        List<JournalEntry> open = new ArrayList<>();
        List<String> skipped = new ArrayList<>();
        int unrepaired = 0;
        for (JournalEntry e : journal) {
            if (e.repaired()) continue;
            unrepaired++;
            if (e.why() != null && !PLANNABLE.contains(e.why())) {
                skipped.add(where(e) + ": not repaired because " + e.reason() + " (no twin changes that)");
            } else if (models.findById(e.task()) == null) {
                skipped.add(where(e) + ": the task " + e.task() + " is not in these models");
            } else {
                open.add(e);
            }
        }
        List<Hypothesis> hypotheses = hypotheses(proposals, coverage);
        List<Suggestion> suggestions = new ArrayList<>();
        Set<JournalEntry> explained = new LinkedHashSet<>();
        for (Hypothesis h : hypotheses) {
            List<Evidence> evidence = new ArrayList<>();
            List<org.reknit.symbolic.OperatorSchema> operators = new WorldOperators(changed(h), derived()).operators();
            for (JournalEntry e : open) {
                Evidence found = tryRepair(e, h, operators);
                if (found != null) {
                    evidence.add(found);
                    explained.add(e);
                }
            }
            if (!evidence.isEmpty()) {
                List<String> twins = new ArrayList<>();
                h.twins().forEach((c, l) -> twins.add(label(c) + ": " + String.join(", ", l.stream().map(Object::toString).toList())));
                suggestions.add(new Suggestion(h.change(), twins, evidence.size(), evidence));
            }
        }
        suggestions.sort(Comparator.comparingInt(Suggestion::repairs).reversed());
        List<String> unexplained = new ArrayList<>();
        for (JournalEntry e : open) if (!explained.contains(e)) unexplained.add(where(e) + ": no single proposed twin or operator repairs it");
        return new Report(journal.size(), unrepaired, open.size(), suggestions, unexplained, skipped);
    }

    private List<Hypothesis> hypotheses(TwinProposals proposals, Coverage.Report coverage) {
        List<Hypothesis> out = new ArrayList<>();
        Map<String, TwinProposals.Proposal> byLabel = new LinkedHashMap<>();
        for (TwinProposals.Proposal p : proposals.proposals()) {
            if (p.translation().empty()) continue;
            byLabel.put(p.site().label(), p);
            out.add(new Hypothesis("add the twin of the " + p.site().label(), Map.of(p.site().condition(), p.translation().literals())));
        }
        for (Coverage.TaskCoverage t : coverage.tasks()) {
            if (t.operator() || t.missingTwins().size() < 2 || t.withMissingTwins() != null) continue;
            Map<Condition, List<Literal>> twins = new LinkedHashMap<>();
            for (String kind : t.missingTwins()) {
                TwinProposals.Proposal p = byLabel.get(kind + " of " + t.task());
                if (p != null) twins.put(p.site().condition(), p.translation().literals());
            }
            if (twins.size() == t.missingTwins().size()) out.add(new Hypothesis("make " + t.task() + " an operator", twins));
        }
        return out;
    }

    private Evidence tryRepair(JournalEntry e, Hypothesis h, List<org.reknit.symbolic.OperatorSchema> operators) {
        List<List<Literal>> goals = new ArrayList<>();
        for (JournalEntry.AskedGoal c : e.candidates()) {
            List<Literal> g = GoalText.parse(c.goal());
            if (g != null) goals.add(g);
        }
        Condition broken = brokenCondition(e);
        if (broken != null && h.twins().containsKey(broken)) goals.add(0, TwinEvaluator.ground(h.twins().get(broken), e.slots()));
        if (goals.isEmpty()) return null;
        List<GroundAtom> atoms = new ArrayList<>();
        for (String s : e.state()) {
            List<Literal> l = GoalText.parse(s);
            if (l == null || l.size() != 1) continue;
            List<String> args = new ArrayList<>();
            for (org.reknit.model.Term t : l.get(0).atom().args()) args.add(t.toString());
            atoms.add(new GroundAtom(l.get(0).atom().predicate(), args));
        }
        Set<String> fluents = new LinkedHashSet<>();
        for (World.Fluent f : world.fluents()) fluents.add(f.pattern().indicator());
        for (List<Literal> goal : goals) {
            PlanningProblem p = new PlanningProblem(e.objects(), operators, SymbolicState.of(atoms), goal, world.rules(), derived(), fluents);
            PlanResult r;
            try {
                r = planner.plan(p, bounds);
            } catch (IllegalArgumentException x) {
                continue;
            }
            if (r.status() == PlanResult.Status.FOUND && !r.plan().isEmpty()) {
                return new Evidence(e.scenario(), e.kind(), e.task(), e.node(), goal.toString().replaceAll("^\\[|\\]$", ""),
                        r.plan().stream().map(Object::toString).toList());
            }
        }
        return null;
    }

    private Condition brokenCondition(JournalEntry e) {
        TaskClass t = models.findById(e.task());
        if (t == null || e.kind() == null) return null;
        try {
            return ConditionSite.broken(models, t, Condition.Kind.valueOf(e.kind().toUpperCase(java.util.Locale.ROOT)));
        } catch (IllegalArgumentException unknownKind) {
            return null;
        }
    }

    /** The models with the hypothesis's twins put on their conditions. */
    private ModelSet changed(Hypothesis h) {
        List<TaskModel> out = new ArrayList<>();
        for (TaskModel m : models.models()) {
            List<TaskClass> tasks = new ArrayList<>();
            for (TaskClass t : m.tasks()) {
                tasks.add(new TaskClass(t.ref(), t.inputs(), t.outputs(), with(t.precondition(), h), with(t.postcondition(), h),
                        t.nestedRecipes(), t.scripts(), t.bindings(), t.metadata(), t.location()));
            }
            out.add(new TaskModel(m.about(), m.file(), tasks, m.recipes(), m.scripts(), m.initScripts(), m.world(), m.metadata(),
                    m.properties()));
        }
        return new ModelSet(out);
    }

    private static Condition with(Condition c, Hypothesis h) {
        if (c == null || !h.twins().containsKey(c)) return c;
        return new Condition(c.kind(), c.script(), new SymbolicCondition(h.twins().get(c), "", c.location()), c.sufficient(), c.location());
    }

    private Set<String> derived() {
        return Set.copyOf(world.derived());
    }

    private static String label(Condition c) {
        return c.kind().name().toLowerCase() + " at " + c.location();
    }

    private static String where(JournalEntry e) {
        return e.scenario() + ": " + e.kind() + " breakdown at " + e.node();
    }
}
