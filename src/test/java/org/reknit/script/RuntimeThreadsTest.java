package org.reknit.script;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.reknit.script.OneThreadAtATime.UsedFromTwoThreads;

/**
 * The confinement of a bare runtime, used without a session: every call enters and leaves it on its own (the
 * compare-and-set and the release store of {@link OneThreadAtATime}), so these are the calls that must still
 * refuse a second thread at once, leave the first undisturbed and let another thread in afterwards.
 */
class RuntimeThreadsTest {
    /** Runs about a second, far below its own bound: long enough for the other thread to arrive meanwhile. */
    private static final String BUSY = "(function () { var t = Date.now(); while (Date.now() - t < 1000) {} return true; })()";

    @Test
    void aSecondThreadIsRefusedAtOnceAndTheFirstCallEndsUndisturbed() throws Exception {
        try (GraalScriptRuntime js = new GraalScriptRuntime(new ScriptPolicy(false, Duration.ofSeconds(30)))) {
            CompiledScript busy = js.compile(BUSY, ScriptMode.EXPRESSION, List.of(), "busy");
            CompiledScript quick = js.compile("true", ScriptMode.EXPRESSION, List.of(), "quick");
            CountDownLatch calling = new CountDownLatch(1);
            AtomicReference<String> firstThread = new AtomicReference<>();
            CompletableFuture<Truth> first = CompletableFuture.supplyAsync(() -> {
                firstThread.set(Thread.currentThread().getName());
                calling.countDown();
                while (true) {
                    try {
                        return js.condition(busy);
                    } catch (UsedFromTwoThreads refused) {
                        // this thread came while the test's own quick call was inside: it may call again
                    }
                }
            });
            assertTrue(calling.await(10, TimeUnit.SECONDS));
            AtomicReference<UsedFromTwoThreads> refusal = new AtomicReference<>();
            while (!first.isDone() && refusal.get() == null) {
                try {
                    js.condition(quick);
                } catch (UsedFromTwoThreads refused) {
                    refusal.set(refused);
                }
            }
            assertEquals(Truth.TRUE, first.get(30, TimeUnit.SECONDS), "the thread inside is not disturbed");
            assertTrue(refusal.get() != null, "a call from another thread while the busy call ran was refused");
            // Refused by the runtime's own confinement, which knows who is inside (GraalJS's refusal does not).
            String message = refusal.get().getMessage();
            assertTrue(message.contains("is in use by thread \"" + firstThread.get() + "\""), message);
            assertTrue(message.contains("confined to one thread at a time"), message);
            assertEquals(Truth.TRUE, js.condition(quick), "after the first thread left, this one may call");
        }
    }

    @Test
    void threadsMayUseARuntimeOneAfterAnother() throws Exception {
        try (GraalScriptRuntime js = new GraalScriptRuntime(ScriptPolicy.sandboxed())) {
            js.runGlobal("var count = 0;", "init");
            CompiledScript bump = js.compile("++count", ScriptMode.EXPRESSION, List.of(), "bump");
            for (int i = 0; i < 3; i++) {
                AtomicReference<Throwable> failed = new AtomicReference<>();
                Thread other = new Thread(() -> {
                    try {
                        js.call(bump);
                    } catch (Throwable t) {
                        failed.set(t);
                    }
                });
                other.start();
                other.join();
                assertNull(failed.get(), () -> "the other thread's call failed: " + failed.get());
                js.call(bump);
            }
            assertEquals(6.0, js.toJava(js.evalGlobal("count", "read")));
        }
    }
}
