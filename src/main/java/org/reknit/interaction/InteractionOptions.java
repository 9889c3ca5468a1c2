package org.reknit.interaction;

import java.io.OutputStream;
import java.time.Duration;

import org.reknit.repair.RepairOptions;

/**
 * How an interaction runs scripts: trusted (they may call Java, as CETask models do) or sandboxed, the time
 * bound of each call (null: the default), and where their {@code print} output goes (null: standard output);
 * and how it repairs breakdowns, with the same options and bounds as an autonomous run (repairs per
 * interaction, nesting, the planner's bounds).
 *
 * @param trustScripts  true lets scripts use Java; false keeps them sandboxed
 * @param scriptTimeout the time bound of one script call, null for the default
 * @param scriptOutput  where scripts print, null for standard output
 * @param repair        repair switched on or off, and its bounds
 * @param snapshots     whether the interaction can be snapshot ({@link Interaction#snapshot()}); off by default, as
 *                      it costs every open (docs/SESSIONS.md, "What a snapshot costs")
 */
public record InteractionOptions(boolean trustScripts, Duration scriptTimeout, OutputStream scriptOutput, RepairOptions repair,
                                 boolean snapshots) {
    /**
     * Scripts as given, repair with its defaults.
     *
     * @param trustScripts  true lets scripts use Java; false keeps them sandboxed
     * @param scriptTimeout the time bound of one script call, null for the default
     * @param scriptOutput  where scripts print, null for standard output
     */
    public InteractionOptions(boolean trustScripts, Duration scriptTimeout, OutputStream scriptOutput) {
        this(trustScripts, scriptTimeout, scriptOutput, RepairOptions.defaults());
    }

    /**
     * Null repair options are the defaults.
     *
     * @param trustScripts  true lets scripts use Java; false keeps them sandboxed
     * @param scriptTimeout the time bound of one script call, null for the default
     * @param scriptOutput  where scripts print, null for standard output
     * @param repair        repair switched on or off, and its bounds; null for the defaults
     * @param snapshots     whether the interaction can be snapshot
     */
    public InteractionOptions {
        if (repair == null) repair = RepairOptions.defaults();
    }

    /**
     * Without snapshots.
     *
     * @param trustScripts  true lets scripts use Java; false keeps them sandboxed
     * @param scriptTimeout the time bound of one script call, null for the default
     * @param scriptOutput  where scripts print, null for standard output
     * @param repair        repair switched on or off, and its bounds; null for the defaults
     */
    public InteractionOptions(boolean trustScripts, Duration scriptTimeout, OutputStream scriptOutput, RepairOptions repair) {
        this(trustScripts, scriptTimeout, scriptOutput, repair, false);
    }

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
    public InteractionOptions withScriptOutput(OutputStream out) { return new InteractionOptions(trustScripts, scriptTimeout, out, repair, snapshots); }

    /**
     * These options with other repair settings.
     *
     * @param options how breakdowns are repaired (on or off, maxRepairs, maxNesting, the planner's bounds)
     * @return these options with that repair
     */
    public InteractionOptions withRepair(RepairOptions options) { return new InteractionOptions(trustScripts, scriptTimeout, scriptOutput, options, snapshots); }

    /**
     * These options with or without snapshots ({@link Interaction#snapshot()}); {@link Interaction#restore} has
     * them on whatever these say.
     *
     * @param on whether the interaction can be snapshot
     * @return these options with that setting
     */
    public InteractionOptions withSnapshots(boolean on) { return new InteractionOptions(trustScripts, scriptTimeout, scriptOutput, repair, on); }
}
