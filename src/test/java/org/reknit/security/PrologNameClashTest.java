package org.reknit.security;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import alice.tuprolog.Struct;
import alice.tuprolog.Term;
import alice.tuprolog.Var;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.model.Atom;
import org.reknit.model.Diagnostic;
import org.reknit.model.Literal;
import org.reknit.model.World;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.model.load.RuleLanguage;
import org.reknit.symbolic.GroundAction;
import org.reknit.symbolic.GroundAtom;
import org.reknit.symbolic.PlanResult;
import org.reknit.symbolic.PlanValidator;
import org.reknit.symbolic.PlannerBounds;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.symbolic.PrologAudit;
import org.reknit.symbolic.PrologStripsPlanner;
import org.reknit.symbolic.SymbolicState;
import org.reknit.world.WorldOperators;

/**
 * Every name in tuProlog's catalog, used by a model as a rule body goal (with unbound arguments, and with a
 * file name in a temporary folder as its first argument), as the head of a rule, and as a fluent. Each
 * attempt ends with a located load error or loads and then runs through the planner and the validator
 * (one planner for all, so that one attempt could poison the next) to a bounded outcome; after each, the
 * clauses the engines hold call nothing but the allow-list, the planner's own predicates and renamed model
 * predicates, no locked builtin was reached, and nothing was written. Reaching {@code halt} would end this
 * JVM and fail the build.
 */
class PrologNameClashTest {
    private static final Set<String> SEARCH_LIBRARY = Set.of("rk_initial/1", "rk_strategy/1", "rk_expand/3",
            "rk_applicable/2", "rk_action/3", "rk_next/3", "rk_take_layer/2", "rk_astar_steps/1", "rk_pop/1", "rk_expand_astar/2",
            "rk_push/3", "rk_goal/1", "rk_holds/2", "rk_atoms/3");

    /** The predicates of the test model itself, which a clash would declare twice. */
    private static final Set<String> OWN = Set.of("open/1", "locked/1", "passable/1");

    @TempDir
    Path dir;

    private final PrologStripsPlanner planner = new PrologStripsPlanner();
    private final Map<String, int[]> counts = new LinkedHashMap<>();

    @Test
    void everyTuPrologNameAsBodyGoalHeadAndFluent() throws IOException {
        Path canary = dir.resolve("canary");
        long refusalsBefore = PrologAudit.refusals();
        for (PrologCatalog.Entry e : PrologCatalog.byIndicator().values()) {
            String call = goalText(e.name(), e.arity(), "D");
            attempt("body goal", e, "", "passable(D) :- open(D), " + goalText(e.name(), e.arity(), null) + ".",
                    RuleLanguage.BUILTINS.contains(e.indicator()));
            if (e.arity() > 0) {
                attempt("body goal on a file", e, "", "passable(D) :- open(D), " + withFile(e, canary) + ".",
                        RuleLanguage.BUILTINS.contains(e.indicator()));
            }
            boolean definable = RuleLanguage.isModelName(e.name()) && !RuleLanguage.isReserved(e.indicator())
                    && !OWN.contains(e.indicator());
            attempt("rule head", e, "", goalText(e.name(), e.arity(), null) + " :- open(door1).\n"
                    + "passable(D) :- open(D), " + call + ".", definable);
            attempt("fluent", e, fluent(e), "passable(D) :- open(D), " + call + ".", definable);
        }
        assertFalse(Files.exists(canary), "a rule wrote " + canary);
        try (Stream<Path> left = Files.list(dir)) {
            assertEquals(List.of(), left.toList(), "files were created");
        }
        assertEquals(refusalsBefore, PrologAudit.refusals(), "model text reached a locked builtin");
        int total = 0;
        StringBuilder summary = new StringBuilder("Prolog name clashes:");
        for (Map.Entry<String, int[]> c : counts.entrySet()) {
            int[] n = c.getValue();
            total += n[0] + n[1];
            summary.append(String.format(" %s %d (%d load errors, %d ran)", c.getKey(), n[0] + n[1], n[0], n[1]));
        }
        System.out.println(summary.append("; total ").append(total));
        assertTrue(total > 1200, "attempts: " + total);
    }

    private void attempt(String kind, PrologCatalog.Entry e, String fluentDecl, String rules, boolean shouldLoad) {
        String label = kind + " " + e.indicator() + " (" + e.library() + ")";
        LoadResult loaded = new ModelLoader().loadString("clash.xml", model(fluentDecl, rules));
        int[] n = counts.computeIfAbsent(kind, k -> new int[2]);
        if (!loaded.ok()) {
            Diagnostic d = loaded.errors().get(0);
            assertTrue(d.location().line() > 0 && d.location().column() > 0, label + ": unlocated " + d);
            assertFalse(shouldLoad, label + " was refused: " + d);
            n[0]++;
            return;
        }
        assertTrue(shouldLoad, label + " loaded:\n" + rules);
        run(label, loaded, e);
        n[1]++;
    }

    private void run(String label, LoadResult loaded, PrologCatalog.Entry e) {
        World world = loaded.models().get(0).world();
        Set<String> fluents = new LinkedHashSet<>();
        world.fluents().forEach(f -> fluents.add(f.pattern().indicator()));
        List<GroundAtom> initial = new ArrayList<>(List.of(GroundAtom.of("locked", "door1")));
        if (fluents.contains(e.indicator())) {
            String[] args = new String[e.arity()];
            java.util.Arrays.fill(args, "door1");
            initial.add(GroundAtom.of(e.name(), args));
        }
        PlanningProblem problem = new PlanningProblem(Map.of("Door", List.of("door1")),
                new WorldOperators(loaded.modelSet(), Set.copyOf(world.derived())).operators(), SymbolicState.of(initial),
                List.of(new Literal(true, new Atom("passable", List.of(new org.reknit.model.Term.Constant("door1"))))),
                world.rules(), Set.copyOf(world.derived()), fluents);
        try {
            PlanResult r = planner.plan(problem, new PlannerBounds(4, 2_000, 2_000));
            assertTrue(r.status() != null, label);
        } catch (IllegalArgumentException refused) {
            // a bounded outcome: the repair loop reports it as the planner call's error
        }
        PlanValidator.validate(problem, List.of(GroundAction.of("unlock", "door1"), GroundAction.of("open", "door1")));
        auditPlanner(label);
        auditValidator(label);
    }

    private void auditPlanner(String label) {
        Set<String> defines = PrologAudit.plannerDefines(planner);
        for (String call : PrologAudit.plannerCalls(planner)) {
            if (RuleLanguage.BUILTINS.contains(call) || defines.contains(call) || SEARCH_LIBRARY.contains(call)
                    || call.equals("catch/3")) continue;
            fail(label + ": the planner's engine can call " + call);
        }
    }

    private void auditValidator(String label) {
        Set<String> defines = PrologAudit.validatorDefines();
        for (String d : defines) {
            if (!d.contains("$d/") && !d.contains("$f/")) fail(label + ": the validator's engine defines " + d);
        }
        for (String call : PrologAudit.validatorCalls()) {
            if (!RuleLanguage.BUILTINS.contains(call) && !defines.contains(call) && !call.contains("$d/") && !call.contains("$f/")) {
                fail(label + ": the validator's engine can call " + call);
            }
        }
    }

    /** The goal as tuProlog itself prints it, arguments unbound (or all {@code arg} when given). */
    private static String goalText(String name, int arity, String arg) {
        if (arity == 0) return new Struct(name).toString();
        Term[] args = new Term[arity];
        for (int i = 0; i < arity; i++) args[i] = arg == null ? new Var("X" + i) : new Var(arg);
        return new Struct(name, args).toString();
    }

    private static String withFile(PrologCatalog.Entry e, Path file) {
        Term[] args = new Term[e.arity()];
        args[0] = new Struct(file.toString());
        for (int i = 1; i < args.length; i++) args[i] = new Var("X" + i);
        return new Struct(e.name(), args).toString();
    }

    private static String fluent(PrologCatalog.Entry e) {
        StringBuilder atom = new StringBuilder(e.name());
        if (e.arity() > 0) {
            atom.append('(');
            for (int i = 0; i < e.arity(); i++) atom.append(i > 0 ? ", " : "").append("V").append(i).append(":Door");
            atom.append(')');
        }
        return "<s:fluent atom=\"" + xml(atom.toString()) + "\" probe=\"true\"/>";
    }

    private static String model(String fluentDecl, String rules) {
        return """
                <taskModel about="urn:reknit:security:clash" xmlns="http://ce.org/cea-2018" xmlns:s="urn:reknit:symbolic:1">
                  <s:world>
                    <s:object name="door1" type="Door" value="world.door1"/>
                    <s:fluent atom="open(D:Door)" probe="D.open"/>
                    <s:fluent atom="locked(D:Door)" probe="D.locked"/>
                    %s
                    <s:rules>
                %s
                    </s:rules>
                  </s:world>
                  <task id="Unlock">
                    <input name="door" type="Door"/>
                    <precondition s:strips="locked(?door)">true</precondition>
                    <postcondition s:strips="not locked(?door)">true</postcondition>
                  </task>
                  <task id="Open">
                    <input name="door" type="Door"/>
                    <precondition s:strips="not locked(?door), not open(?door)">true</precondition>
                    <postcondition s:strips="open(?door)">true</postcondition>
                  </task>
                  <task id="Pass">
                    <input name="door" type="Door"/>
                    <precondition s:strips="passable(?door)">true</precondition>
                  </task>
                </taskModel>
                """.formatted(fluentDecl, xml(rules));
    }

    private static String xml(String text) {
        return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }
}
