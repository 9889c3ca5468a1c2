package org.reknit.api;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.repair.RunOutcome;
import org.reknit.script.OneThreadAtATime.UsedFromTwoThreads;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioParser;

/** A session is confined to one thread at a time, with Reknit's own error for a second thread. */
class SessionThreadsTest {
    /** Its one primitive waits until the test lets it go, so the test knows a thread is inside the run. */
    private static final String MODEL = """
            <taskModel about="urn:reknit:test:threads" xmlns="http://ce.org/cea-2018">
              <script init="true">var world = { go: false, done: false };</script>
              <task id="Slow">
                <postcondition>world.done</postcondition>
                <script>inside(); var t = Date.now(); while (!world.go &amp;&amp; Date.now() - t &lt; 1500) { } world.done = true;</script>
              </task>
            </taskModel>
            """;

    private static LoadResult load(Path dir) throws Exception {
        return load(dir, "slow.xml", MODEL);
    }

    private static LoadResult load(Path dir, String name, String xml) throws Exception {
        Path model = dir.resolve(name);
        Files.writeString(model, xml);
        LoadResult loaded = new ModelLoader().load(List.of(model));
        assertTrue(loaded.ok(), String.valueOf(loaded.errors()));
        return loaded;
    }

    /**
     * Trusted, so that the primitive can wait in Java until the test lets it go (no busy wait); with a long
     * script budget, so that the watchdog does not stop the wait on a busy machine.
     */
    private static final String WAITING_MODEL = """
            <taskModel about="urn:reknit:test:threads2" xmlns="http://ce.org/cea-2018">
              <script init="true">var world = { done: false };</script>
              <task id="Waits">
                <postcondition>world.done</postcondition>
                <script>Java.type("org.reknit.api.ThreadGate").waitInside(); world.done = true;</script>
              </task>
            </taskModel>
            """;
    private static final CountDownLatch INSIDE = ThreadGate.INSIDE;
    private static final CountDownLatch RELEASE = ThreadGate.RELEASE;

    @Test
    void aSecondThreadIsToldTheSessionIsInUseAndTheFirstFinishes(@TempDir Path dir) throws Exception {
        LoadResult loaded = load(dir, "waits.xml", WAITING_MODEL);
        Scenario scenario = ScenarioParser.parse("threads.json", "{ \"goal\": \"Waits\" }");
        try (Session session = Session.open(loaded, scenario,
                RunOptions.defaults().withTrust(true).withScriptTimeout(java.time.Duration.ofSeconds(60)))) {
            CompletableFuture<RunReport> first = CompletableFuture.supplyAsync(session::run);
            boolean inside = INSIDE.await(30, TimeUnit.SECONDS);
            assertTrue(inside, () -> "the first thread is inside the primitive's script: " + describe(first));
            UsedFromTwoThreads scriptRefused = assertThrows(UsedFromTwoThreads.class,
                    () -> session.engine().runtime().evalGlobal("1 + 1", "second thread"));
            assertTrue(scriptRefused.getMessage().contains("confined to one thread at a time"), scriptRefused.getMessage());
            UsedFromTwoThreads runRefused = assertThrows(UsedFromTwoThreads.class, session::run);
            assertTrue(runRefused.getMessage().contains("is in use by thread"), runRefused.getMessage());
            RELEASE.countDown();
            RunReport report = first.get(30, TimeUnit.SECONDS);
            assertEquals(RunOutcome.SUCCEEDED, report.outcome(), "the first thread's run is not disturbed: " + report.reason());
        } finally {
            RELEASE.countDown();
        }
    }

    @Test
    void aSecondThreadsEngineStepIsRefusedBeforeItChangesAnything(@TempDir Path dir) throws Exception {
        LoadResult loaded = load(dir, "waits.xml", WAITING_MODEL.replace("waitInside()", "waitInsideStep()"));
        Scenario scenario = ScenarioParser.parse("threads.json", "{ \"goal\": \"Waits\" }");
        try (Session session = Session.open(loaded, scenario,
                RunOptions.defaults().withTrust(true).withScriptTimeout(java.time.Duration.ofSeconds(60)))) {
            List<String> emittedBy = new java.util.concurrent.CopyOnWriteArrayList<>();
            session.subscribe(event -> emittedBy.add(Thread.currentThread().getName()));
            CompletableFuture<Void> first = CompletableFuture.runAsync(() -> {
                for (int i = 0; i < 20 && !(session.engine().step() instanceof org.reknit.engine.StepResult.Finished); i++) { }
            });
            assertTrue(ThreadGate.STEP_INSIDE.await(30, TimeUnit.SECONDS), "the first thread is inside the primitive");
            String me = Thread.currentThread().getName();
            UsedFromTwoThreads refused = assertThrows(UsedFromTwoThreads.class, () -> session.engine().step());
            assertTrue(refused.getMessage().contains("is in use by thread"), refused.getMessage());
            assertTrue(!emittedBy.contains(me), "the refused step emitted nothing: " + emittedBy);
            boolean atAScriptCall = java.util.Arrays.stream(refused.getStackTrace())
                    .anyMatch(f -> f.getClassName().endsWith(".TimedExecutor"));
            assertTrue(!atAScriptCall, "refused as the step begins, not at its first script call");
            ThreadGate.STEP_RELEASE.countDown();
            first.get(30, TimeUnit.SECONDS);
            assertEquals(Boolean.TRUE, session.engine().runtime().toJava(
                    session.engine().runtime().evalGlobal("world.done", "after")), "the first thread's steps finished");
        } finally {
            ThreadGate.STEP_RELEASE.countDown();
        }
    }

    private static String describe(CompletableFuture<RunReport> f) {
        try {
            RunReport r = f.get();
            return r.outcome() + ": " + r.reason() + " " + r.scriptErrors();
        } catch (Exception e) {
            return e.toString();
        }
    }

    @Test
    void threadsMayUseASessionOneAfterAnother(@TempDir Path dir) throws Exception {
        LoadResult loaded = load(dir);
        Scenario scenario = ScenarioParser.parse("threads.json", "{ \"goal\": \"Slow\" }");
        try (Session session = Session.open(loaded, scenario, RunOptions.defaults())) {
            session.engine().runtime().runGlobal("function inside() { world.go = true; }", "test");
            RunReport report = CompletableFuture.supplyAsync(session::run).get(30, TimeUnit.SECONDS);
            assertEquals(RunOutcome.SUCCEEDED, report.outcome());
            assertEquals(Boolean.TRUE, session.engine().runtime().toJava(
                    session.engine().runtime().evalGlobal("world.done", "after")));
        }
    }

    @Test
    void sessionsOpenedRunAndClosedLeaveNoThreadBehind(@TempDir Path dir) throws Exception {
        LoadResult loaded = load(dir);
        Scenario scenario = ScenarioParser.parse("threads.json", "{ \"goal\": \"Slow\" }");
        int before = Thread.activeCount();
        for (int i = 0; i < 50; i++) {
            try (Session session = Session.open(loaded, scenario, RunOptions.defaults())) {
                session.engine().runtime().runGlobal("function inside() { world.go = true; }", "test");
                assertEquals(RunOutcome.SUCCEEDED, session.run().outcome());
            }
        }
        long until = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (Thread.activeCount() > before && System.nanoTime() < until) Thread.sleep(20);
        assertTrue(Thread.activeCount() <= before, "threads: " + before + " before, " + Thread.activeCount() + " after");
    }
}
