package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.script.ScriptPolicy;

/**
 * Differential test: the same generated models run on Reknit's engine and on the reference engine (Disco's
 * console, whose agent runs a goal on its own), and their end states are compared: the goal's status
 * (done, succeeded, failed, or still live because it is stuck) and the primitives executed, in order.
 *
 * <p>The reference engine is not part of the project. The test runs only when the system property
 * {@code reknit.oracle} names a file holding the class path of Disco rebuilt for Java 17 (docs/ENGINE.md says
 * how); otherwise it is skipped, saying so. The models come from {@link EngineProperties.RandomModel} with the
 * parts where the two hosts differ by design left out: a single recipe per task (Disco asks "How shall we
 * achieve X?" where there are several), no optional steps (Disco asks about them and waits; Reknit's agent
 * declines them), no repeated steps (a known difference: the reference leaves the inputs of a later copy
 * unbound and asks who executes it, Reknit gives it the first copy's; docs/ENGINE.md), and no recursion
 * (Disco's agent would recurse within one turn without a step limit).
 */
class EngineDifferentialTest {
    private static final int MODELS = 40;
    private static final int NEXTS = 3;
    /**
     * Models on which the two engines are known to differ, with the reason (docs/ENGINE.md, differences). The
     * test fails if another model differs, and if one of these stops differing (so the list stays true).
     */
    private static final Map<Integer, String> KNOWN = Map.of(
            17, "every step of the goal succeeded fortuitously, so nothing occurred: CETask does not judge a plan that"
                    + " never started by its postcondition (done), Reknit does (failed: the postcondition is false)");
    private static final Pattern EXECUTED = Pattern.compile("^    Agent execute (M\\d+T\\d+)\\b");
    private static final Pattern TOP = Pattern.compile("^\\[Achieve (M\\d+T0)\\b[^\\]]*\\](.*)$");

    @TempDir
    Path work;

    record Outcome(String goal, List<String> executed) { }

    @Test
    void reknitAndTheReferenceEngineEndTheSameWayOnGeneratedModels() throws Exception {
        String classpathFile = System.getProperty("reknit.oracle");
        assumeTrue(classpathFile != null && Files.isRegularFile(Path.of(classpathFile)),
                "no reference engine (-Dreknit.oracle=FILE with Disco's class path): skipped");
        String classpath = Files.readString(Path.of(classpathFile)).strip();
        List<Outcome> reknit = new ArrayList<>();
        StringBuilder script = new StringBuilder();
        for (int k = 0; k < MODELS; k++) {
            Random random = new Random(1_000L + k);
            String xml = model(random, k);
            int c = random.nextInt(50);
            Path file = work.resolve("m" + k + ".xml");
            Files.writeString(file, xml, StandardCharsets.UTF_8);
            reknit.add(runReknit(xml, k, c));
            script.append("load ").append(file.toAbsolutePath()).append('\n')
                    .append("eval world.c = ").append(c).append('\n')
                    .append("task M").append(k).append("T0 / 1\n");
            for (int i = 0; i < NEXTS; i++) script.append("next\n");
            script.append("status\nclear\n");
        }
        script.append("quit\n");
        List<Outcome> reference = runReference(classpath, script.toString());
        assertEquals(MODELS, reference.size(), "the reference engine's log has one status per model");
        List<String> differ = new ArrayList<>();
        for (int k = 0; k < MODELS; k++) {
            boolean same = reknit.get(k).equals(reference.get(k));
            if (same == KNOWN.containsKey(k)) {
                differ.add("model " + k + (same ? " agrees now, though listed as known to differ" : " differs")
                        + ": Reknit " + reknit.get(k) + ", reference " + reference.get(k));
            }
        }
        assertTrue(differ.isEmpty(), String.join("\n", differ));
    }

    /** A generated model whose task ids are M{k}T{i}, so that one console session can load them all. */
    static String model(Random random, int k) {
        String xml = EngineProperties.RandomModel.xml(random, true);
        return xml.replace("urn:reknit:random", "urn:reknit:random:" + k).replaceAll("\"T(\\d+)\"", "\"M" + k + "T$1\"");
    }

    private static Outcome runReknit(String xml, int k, int c) {
        try (EngineFixture f = EngineFixture.ofXml("m" + k + ".xml", xml, ScriptPolicy.sandboxed(),
                new EngineOptions(null, null, 200, 3))) {
            f.engine.successOnlyFromSufficientPostconditions(true);
            f.runtime.runGlobal("world.c = " + c, "seed");
            f.start("M" + k + "T0", Map.of("x", "1"));
            StepResult r = f.run();
            String goal;
            if (r instanceof StepResult.Finished) {
                goal = f.engine.goal().status() == NodeStatus.SUCCEEDED ? "succeeded"
                        : f.engine.goal().status() == NodeStatus.FAILED ? "failed" : "done";
            } else if (r instanceof StepResult.BrokeDown b && b.breakdown().kind() == BreakdownKind.POSTCONDITION) {
                goal = "failed";
            } else {
                goal = "live";   // stuck: a false precondition or applicability; Disco's goal stays live
            }
            return new Outcome(goal, f.executedTasks());
        }
    }

    private List<Outcome> runReference(String classpath, String script) throws IOException, InterruptedException {
        Path file = work.resolve("differential");
        Files.writeString(file, script, StandardCharsets.UTF_8);
        Process p = new ProcessBuilder("java", "-Xmx512m", "-Djava.awt.headless=true", "-Djava.io.tmpdir=" + work,
                "-cp", classpath, "edu.wpi.disco.Disco", file.toString())
                .directory(work.toFile()).redirectErrorStream(true).redirectOutput(work.resolve("stdout").toFile()).start();
        assertTrue(p.waitFor(10, TimeUnit.MINUTES), "the reference engine did not end");
        Path log = work.resolve("differential.test");
        assertTrue(Files.isRegularFile(log), () -> "no log from the reference engine: " + read(work.resolve("stdout")));
        return parse(Files.readAllLines(log, StandardCharsets.UTF_8));
    }

    private static String read(Path p) {
        try {
            return Files.readString(p);
        } catch (IOException e) {
            return e.toString();
        }
    }

    /** Per model: the primitives the agent executed (answer lines, four spaces in) and the goal's flags in {@code status}. */
    static List<Outcome> parse(List<String> log) {
        List<Outcome> out = new ArrayList<>();
        List<String> executed = new ArrayList<>();
        boolean inStatus = false;
        for (String line : log) {
            if (line.startsWith("  > ")) {
                inStatus = line.equals("  > status");
                if (line.startsWith("  > clear")) executed = new ArrayList<>();
                continue;
            }
            Matcher e = EXECUTED.matcher(line);
            if (!inStatus && e.find()) executed.add(e.group(1));
            Matcher t = TOP.matcher(line);
            if (inStatus && t.matches()) {
                String flags = t.group(2);
                String goal = flags.contains("-succeeded") ? "succeeded" : flags.contains("-failed") ? "failed"
                        : flags.contains("-done") ? "done" : "live";
                out.add(new Outcome(goal, executed));
            }
        }
        return out;
    }
}
