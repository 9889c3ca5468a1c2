package org.reknit.script;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/** Every runtime of the JVM is watched by one thread, and the time bounds hold as with a thread each. */
class WatchdogThreadTest {
    private static long watchdogThreads() {
        return Thread.getAllStackTraces().keySet().stream()
                .filter(t -> t.isAlive() && t.getName().equals(WatchdogThread.NAME)).count();
    }

    private static ScriptFailure endlessLoop(GraalScriptRuntime js) {
        return assertThrows(ScriptFailure.class, () -> js.runGlobal("while (true) {}", "loop"));
    }

    @Test
    void manyOpenRuntimesShareOneWatchdogThreadAndEachIsStillBounded() throws Exception {
        List<GraalScriptRuntime> open = new ArrayList<>();
        try {
            for (int i = 0; i < 300; i++) open.add(new GraalScriptRuntime(new ScriptPolicy(false, Duration.ofMillis(150))));
            assertEquals(1, watchdogThreads(), "300 open runtimes, one watchdog thread");
            for (GraalScriptRuntime js : List.of(open.get(0), open.get(150), open.get(299))) {
                assertEquals(ScriptFailure.Reason.TIMEOUT, endlessLoop(js).reason());
                assertEquals(2, ((Number) js.toJava(js.evalGlobal("1 + 1", "after"))).intValue(), "usable after the timeout");
            }
        } finally {
            open.forEach(GraalScriptRuntime::close);
        }
        long until = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (watchdogThreads() > 0 && System.nanoTime() < until) Thread.sleep(20);
        assertEquals(0, watchdogThreads(), "the watchdog thread ends once no runtime is open");
    }

    @Test
    void aScriptStuckInJavaDoesNotDelayTheOtherRuntimesTimeouts() throws Exception {
        JavaSpinner.stop = false;
        GraalScriptRuntime trusted = new GraalScriptRuntime(new ScriptPolicy(true, Duration.ofMillis(1000)));
        StringBuilder stuckFailure = new StringBuilder();
        GraalScriptRuntime sandboxed = new GraalScriptRuntime(new ScriptPolicy(false, Duration.ofMillis(150)));
        try {
            CompletableFuture<Void> stuck = CompletableFuture.runAsync(() -> {
                try {
                    trusted.runGlobal("Java.type('" + JavaSpinner.class.getName() + "').spinUntilTold()", "stuck");
                } catch (ScriptFailure f) {
                    stuckFailure.append(f.describe()); // stopped once the Java code returns
                }
            });
            long until = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
            while (!JavaSpinner.spinning && System.nanoTime() < until) Thread.sleep(5);
            assertTrue(JavaSpinner.spinning, () -> "the trusted script is inside the Java code: " + stuckFailure);
            Thread.sleep(1500); // past its budget: its interrupt is now pending, blocked on the Java code
            // A hang detector, not a timing assertion: a watchdog blocked by the first runtime never stops this one.
            ScriptFailure stopped = assertTimeoutPreemptively(Duration.ofSeconds(120), () -> endlessLoop(sandboxed));
            assertEquals(ScriptFailure.Reason.TIMEOUT, stopped.reason());
            assertTrue(JavaSpinner.spinning, "the other runtime was stopped while the first was still stuck");
            JavaSpinner.stop = true;
            stuck.get(60, TimeUnit.SECONDS);
            assertFalse(JavaSpinner.spinning);
            assertTrue(stuckFailure.toString().contains("ran longer than 1000 ms"), stuckFailure::toString);
        } finally {
            JavaSpinner.stop = true;
            trusted.close();
            sandboxed.close();
        }
    }
}
