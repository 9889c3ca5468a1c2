package org.reknit.cli.bench;

import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.Engine;

/**
 * The floor of a short command's start-up (scripts/bench-startup): a JVM that creates one GraalJS engine and
 * context, as Reknit's sandboxed runtime does, evaluates one expression and exits. No Reknit code runs.
 * With {@code -v} it prints, on stderr, the milliseconds since JVM start at which each step ended.
 */
public final class BareGraalContext {
    private BareGraalContext() {
    }

    public static void main(String[] args) {
        boolean verbose = args.length > 0 && args[0].equals("-v");
        long start = ProcessHandle.current().info().startInstant().map(i -> i.toEpochMilli()).orElse(0L);
        stamp(verbose, "main", start);
        try (Engine engine = Engine.newBuilder("js").option("engine.WarnInterpreterOnly", "false").build()) {
            stamp(verbose, "engine", start);
            try (Context context = Context.newBuilder("js").engine(engine).build()) {
                stamp(verbose, "context", start);
                int two = context.eval("js", "1 + 1").asInt();
                stamp(verbose, "eval", start);
                if (two != 2) throw new AssertionError("1 + 1 = " + two);
            }
        }
    }

    private static void stamp(boolean verbose, String step, long start) {
        if (verbose) System.err.println(step + " " + (System.currentTimeMillis() - start) + " ms");
    }
}
