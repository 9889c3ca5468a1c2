package org.reknit.interaction;

import java.io.OutputStream;
import java.time.Duration;

/**
 * How an interaction runs scripts: trusted (they may call Java, as CETask models do) or sandboxed, the time
 * bound of each call (null: the default), and where their {@code print} output goes (null: standard output).
 *
 * @param trustScripts  true lets scripts use Java; false keeps them sandboxed
 * @param scriptTimeout the time bound of one script call, null for the default
 * @param scriptOutput  where scripts print, null for standard output
 */
public record InteractionOptions(boolean trustScripts, Duration scriptTimeout, OutputStream scriptOutput) {
    /** {@return sandboxed scripts, the default time bound, output to standard output} */
    public static InteractionOptions sandboxed() { return new InteractionOptions(false, null, null); }

    /** {@return trusted scripts (they may call Java), the default time bound, output to standard output} */
    public static InteractionOptions trusted() { return new InteractionOptions(true, null, null); }

    /**
     * These options with another output for what scripts print.
     *
     * @param out where scripts print
     * @return these options with that output
     */
    public InteractionOptions withScriptOutput(OutputStream out) { return new InteractionOptions(trustScripts, scriptTimeout, out); }
}
