package org.reknit.cli;

import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.ScriptPolicy;
import org.reknit.script.ScriptRuntime;

/**
 * The sandboxed runtime that {@code run} and {@code validate} parse the models' scripts with, started on a
 * thread of its own as the process starts. GraalJS's first engine and context are about half of a short
 * command's time; begun in {@link Main#main} they are built on the second core while picocli reads the
 * command line and the models load, instead of after. Nothing runs in it before a command takes it, so a
 * command that never does (bad usage, help) loses nothing but the thread's work.
 */
final class ScriptCheckerInAdvance {
    private static final List<String> COMMANDS = List.of("run", "validate");
    private static CompletableFuture<ScriptRuntime> started;

    private ScriptCheckerInAdvance() {
    }

    /** Whether this command line will parse scripts: run, and validate unless told to skip that pass. */
    static boolean wanted(String[] args) {
        return args.length > 0 && COMMANDS.contains(args[0]) && !Arrays.asList(args).contains("--no-script-check");
    }

    static synchronized void start() {
        if (started != null) return;
        CompletableFuture<ScriptRuntime> runtime = new CompletableFuture<>();
        Thread thread = new Thread(() -> {
            try {
                runtime.complete(new GraalScriptRuntime(ScriptPolicy.sandboxed()));
            } catch (Throwable t) {
                runtime.completeExceptionally(t);
            }
        }, "reknit-script-checker");
        thread.setDaemon(true);
        thread.start();
        started = runtime;
    }

    /**
     * The runtime started in advance (once: the taker closes it), or a new one when none was started, as in
     * tests that call {@link Main#run}. A failure to start it is thrown here, as if it had been made here.
     */
    static ScriptRuntime take() {
        CompletableFuture<ScriptRuntime> runtime;
        synchronized (ScriptCheckerInAdvance.class) {
            runtime = started;
            started = null;
        }
        if (runtime == null) return new GraalScriptRuntime(ScriptPolicy.sandboxed());
        try {
            return runtime.join();
        } catch (CompletionException e) {
            if (e.getCause() instanceof RuntimeException r) throw r;
            if (e.getCause() instanceof Error r) throw r;
            throw e;
        }
    }
}
