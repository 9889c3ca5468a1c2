package org.reknit.script;

import java.time.Duration;

/**
 * How much a model's scripts may do. Untrusted (the default): no Java, no files, no exit, no threads.
 * Trusted: host access as in Disco ({@code Packages}, {@code java.lang.System...}). Every call is bounded
 * by {@code timeout}.
 */
public record ScriptPolicy(boolean trusted, Duration timeout) {
    public static final Duration DEFAULT_TIMEOUT = Duration.ofSeconds(2);

    public static ScriptPolicy sandboxed() {
        return new ScriptPolicy(false, DEFAULT_TIMEOUT);
    }

    public static ScriptPolicy trusting() {
        return new ScriptPolicy(true, DEFAULT_TIMEOUT);
    }
}
