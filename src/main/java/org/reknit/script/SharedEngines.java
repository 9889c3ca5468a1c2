package org.reknit.script;

import org.graalvm.polyglot.Engine;

/**
 * One polyglot engine per trust level, shared by every runtime of the JVM: the first engine costs
 * about half a second, a context on an existing one a few milliseconds. Two engines because GraalJS
 * requires every context of an engine to have the same host access configuration.
 */
final class SharedEngines {
    private static volatile Engine sandboxed;
    private static volatile Engine trusted;

    private SharedEngines() {
    }

    static Engine forPolicy(ScriptPolicy policy) {
        return policy.trusted() ? trusted() : sandboxed();
    }

    private static Engine sandboxed() {
        Engine engine = sandboxed;
        if (engine == null) {
            synchronized (SharedEngines.class) {
                if (sandboxed == null) {
                    sandboxed = newEngine();
                }
                engine = sandboxed;
            }
        }
        return engine;
    }

    private static Engine trusted() {
        Engine engine = trusted;
        if (engine == null) {
            synchronized (SharedEngines.class) {
                if (trusted == null) {
                    trusted = newEngine();
                }
                engine = trusted;
            }
        }
        return engine;
    }

    private static Engine newEngine() {
        // A stock JDK has no Graal compiler: the interpreter is expected, its warning is noise.
        return Engine.newBuilder("js")
                .option("engine.WarnInterpreterOnly", "false")
                .build();
    }
}
