package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import org.reknit.script.ScriptPolicy;

/**
 * Properties that hold for CETask's engine and must for Reknit's, over generated models (random recipes,
 * bindings, optional and repeated steps, applicability, pre- and postconditions over a JS counter that the
 * primitives change): no exception escapes a step, statuses only move forward (except where a retry
 * reopens a failed attempt, which it announces), a goal never ends both succeeded and failed, and the step
 * limit is honoured. The reference engine is not run here (it lives outside the project).
 */
class EngineProperties {

    @Property(tries = 60)
    void stepsKeepTheEngineInvariants(@ForAll long seed) {
        Random random = new Random(seed);
        String xml = RandomModel.xml(random);
        int maxSteps = 5 + random.nextInt(150);
        try (EngineFixture f = EngineFixture.ofXml("random-" + seed + ".xml", xml, ScriptPolicy.sandboxed(),
                new EngineOptions(null, null, maxSteps, 3))) {
            f.runtime.runGlobal("world.c = " + random.nextInt(50), "seed");
            f.start("T0", Map.of("x", "1"));
            Map<Node, Integer> rank = new HashMap<>();
            int calls = 0;
            int retriesSeen = 0;
            StepResult r;
            while (true) {
                r = f.engine.step();
                calls++;
                int retries = f.events(EngineEvents.Retried.class).size();
                boolean retried = retries > retriesSeen;
                retriesSeen = retries;
                for (Node n : nodes(f.engine.goal())) {
                    int now = rank(n.status());
                    Integer before = rank.put(n, now);
                    if (before != null && !retried) {
                        int b = before;
                        assertTrue(now >= b, () -> "seed " + seed + ": " + n.path() + " went back to " + n.status() + "\n" + f.tree());
                    }
                }
                if (r instanceof StepResult.BrokeDown b) {
                    f.engine.giveUp(b.breakdown());
                    continue;
                }
                if (r instanceof StepResult.Finished || r instanceof StepResult.StepLimit || r instanceof StepResult.Waiting) break;
                assertTrue(calls <= maxSteps + 5, "seed " + seed + ": more steps than the limit allows");
            }
            if (r instanceof StepResult.StepLimit s) assertEquals(maxSteps, s.steps());
            assertTrue(f.engine.primitivesRun() <= maxSteps, "seed " + seed);
            // A failed attempt of the goal may be retried with another recipe (CETask's retry: the attempt keeps its
            // FAILED verdict); what must never happen is a verdict after SUCCEEDED, or a second verdict without a retry.
            List<Object> goalHistory = new ArrayList<>();
            for (Object e : f.events(Object.class)) {
                if (e instanceof EngineEvents.Finished fin && fin.node().id() == f.engine.goal().serial()) goalHistory.add(fin.status());
                if (e instanceof EngineEvents.Retried ret && ret.node().id() == f.engine.goal().serial()) goalHistory.add("retried");
            }
            for (int i = 0; i < goalHistory.size(); i++) {
                Object h = goalHistory.get(i);
                boolean last = i == goalHistory.size() - 1;
                if (h == NodeStatus.SUCCEEDED) {
                    assertTrue(last, () -> "seed " + seed + ": the goal succeeded and then " + goalHistory);
                } else if (h == NodeStatus.FAILED && !last) {
                    assertEquals("retried", goalHistory.get(i + 1), () -> "seed " + seed + ": the goal failed and then " + goalHistory);
                }
            }
        }
    }

    private static int rank(NodeStatus s) {
        if (s.isFinished()) return 2;
        return s == NodeStatus.STARTED ? 1 : 0;
    }

    private static List<Node> nodes(Node root) {
        List<Node> out = new ArrayList<>();
        ArrayDeque<Node> todo = new ArrayDeque<>();
        todo.push(root);
        while (!todo.isEmpty()) {
            Node n = todo.pop();
            out.add(n);
            for (Decomposition<Node> d : n.history()) d.children().forEach(todo::push);
            n.children().forEach(todo::push);
        }
        return out;
    }

    /** A random task model: T0 is the goal; a recipe of Ti uses tasks Tj with j > i, and now and then Ti itself. */
    static final class RandomModel {
        private RandomModel() { }

        static String xml(Random random) {
            return xml(random, false);
        }

        /**
         * With {@code comparable}, only what both hosts do alike on their own: one recipe per task, no optional
         * steps, no repeated steps, no recursion (see {@link EngineDifferentialTest}).
         */
        static String xml(Random random, boolean comparable) {
            int tasks = 3 + random.nextInt(5);
            StringBuilder b = new StringBuilder("<taskModel about=\"urn:reknit:random\" xmlns=\"http://ce.org/cea-2018\">\n");
            b.append("  <script init=\"true\">var world = { c: 0 };</script>\n");
            for (int i = 0; i < tasks; i++) {
                boolean primitive = i == tasks - 1 || i > 0 && random.nextInt(3) == 0;
                b.append("  <task id=\"T").append(i).append("\">\n    <input name=\"x\" type=\"number\"/>\n");
                if (random.nextInt(4) == 0) b.append("    <precondition>world.c % 5 != ").append(random.nextInt(5)).append("</precondition>\n");
                if (random.nextInt(3) == 0) {
                    b.append("    <postcondition sufficient=\"").append(random.nextBoolean()).append("\">world.c % 4 != ")
                            .append(random.nextInt(4)).append("</postcondition>\n");
                }
                if (primitive) {
                    b.append("    <script>world.c = (world.c * 7 + ").append(1 + random.nextInt(9)).append(") % 101;</script>\n");
                } else {
                    int recipes = comparable ? 1 : 1 + random.nextInt(2);
                    for (int r = 0; r < recipes; r++) recipe(b, random, i, tasks, r, comparable);
                }
                b.append("  </task>\n");
            }
            return b.append("</taskModel>\n").toString();
        }

        private static void recipe(StringBuilder b, Random random, int owner, int tasks, int index, boolean comparable) {
            boolean ordered = random.nextInt(4) != 0;
            b.append("    <subtasks id=\"r").append(owner).append('_').append(index).append("\"")
                    .append(ordered ? "" : " ordered=\"false\"").append(">\n");
            int steps = 1 + random.nextInt(3);
            List<String> names = new ArrayList<>();
            for (int s = 0; s < steps; s++) {
                int task = random.nextInt(12) == 0 && !comparable ? owner : owner + 1 + random.nextInt(tasks - owner - 1);
                String name = "s" + s;
                names.add(name);
                int min = random.nextInt(4) == 0 ? 0 : 1;
                int max = Math.max(min, 1 + (random.nextInt(4) == 0 ? random.nextInt(3) : 0));
                // Repeats stay out: the reference leaves a later copy's inputs unbound (docs/ENGINE.md, differences).
                if (comparable) min = max = 1;
                b.append("      <step name=\"").append(name).append("\" task=\"T").append(task).append("\"")
                        .append(min == 1 ? "" : " minOccurs=\"" + min + "\"").append(max == 1 ? "" : " maxOccurs=\"" + max + "\"");
                if (!ordered && s > 0 && random.nextBoolean()) b.append(" requires=\"s").append(random.nextInt(s)).append("\"");
                b.append("/>\n");
            }
            if (random.nextInt(3) == 0) b.append("      <applicable>world.c % 2 == ").append(random.nextInt(2)).append("</applicable>\n");
            for (String name : names) {
                if (random.nextBoolean()) b.append("      <binding slot=\"$").append(name).append(".x\" value=\"$this.x\"/>\n");
                else if (random.nextInt(3) == 0) b.append("      <binding slot=\"$").append(name).append(".x\" value=\"$this.x + 1\"/>\n");
            }
            b.append("    </subtasks>\n");
        }
    }
}
