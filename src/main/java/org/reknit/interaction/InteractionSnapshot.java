package org.reknit.interaction;

import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.reknit.engine.BreakdownKind;
import org.reknit.engine.EngineState;
import org.reknit.engine.SnapshotFile;
import org.reknit.model.load.ModelDigest;
import org.reknit.repair.RepairAttempt;
import org.reknit.repair.Repairer;

/**
 * The whole state of an {@link Interaction} between two turns, as JSON (docs/SESSIONS.md, "Dialogues"): the
 * models (each named by its digest), the task tree with every top-level goal, the JavaScript world, and the
 * Guide's discourse state: the focus, what it proposed or asked and what the user accepted or rejected,
 * authorized mode, verbose phrasing, the turns taken, the recipes that failed for a plan, and the repair
 * bookkeeping (repairs made, failed occurrences not yet repaired, breakdowns given up). {@link Interaction#restore}
 * goes on from it, in this JVM or another, without running a grounding script again.
 *
 * @param format        always {@link #FORMAT}
 * @param version       the format's version ({@link #VERSION})
 * @param models        the models, in load order, with their digests (those loaded during the dialogue included)
 * @param engine        the task tree and the engine's counters
 * @param world         the JavaScript world, with every node's {@code $this}
 * @param focus         the serial of the focus, -1 for none
 * @param proposed      the serial of the plan proposed or asked about, -1 for none
 * @param accepted      the serial of the plan the user accepted, -1 for none
 * @param rejected      the serial of the plan the user rejected, -1 for none
 * @param authorized    the Guide's authorized mode
 * @param verbose       verbose phrasing
 * @param turnsTaken    the turns taken so far
 * @param failedRecipes the recipes that failed for a plan
 * @param repair        the repair bookkeeping, null when the dialogue repairs nothing
 */
public record InteractionSnapshot(String format, int version, List<ModelDigest> models, EngineState engine, JsonNode world,
                                  int focus, int proposed, int accepted, int rejected, boolean authorized, boolean verbose,
                                  long turnsTaken, List<FailedRecipes> failedRecipes, RepairState repair) {
    /** The value of {@code format}. */
    public static final String FORMAT = "reknit-interaction-snapshot";
    /** The version this Reknit writes and reads. */
    public static final int VERSION = 1;

    /**
     * Copies the lists.
     *
     * @param format        {@link #FORMAT}
     * @param version       {@link #VERSION}
     * @param models        the models with their digests
     * @param engine        the task tree and the engine's counters
     * @param world         the JavaScript world
     * @param focus         the focus's serial or -1
     * @param proposed      the proposed plan's serial or -1
     * @param accepted      the accepted plan's serial or -1
     * @param rejected      the rejected plan's serial or -1
     * @param authorized    authorized mode
     * @param verbose       verbose phrasing
     * @param turnsTaken    turns taken
     * @param failedRecipes the recipes that failed for a plan
     * @param repair        the repair bookkeeping or null
     */
    public InteractionSnapshot {
        models = List.copyOf(models);
        failedRecipes = List.copyOf(failedRecipes);
    }

    /**
     * Recipes that failed for one plan: it no longer takes them.
     *
     * @param node    the plan's serial
     * @param recipes the recipes' ids
     */
    public record FailedRecipes(int node, List<String> recipes) {
        /**
         * Copies the list.
         *
         * @param node    the plan's serial
         * @param recipes the recipes' ids
         */
        public FailedRecipes {
            recipes = List.copyOf(recipes);
        }
    }

    /**
     * What the dialogue's repair keeps between turns.
     *
     * @param progress repair attempts and repairs made (maxRepairs counts them)
     * @param failures occurrences that failed and are still to be repaired, oldest first
     * @param givenUp  breakdowns the repairer could not mend, not asked again until someone acts
     */
    public record RepairState(Repairer.Progress progress, List<Failure> failures, List<GivenUp> givenUp) {
        /**
         * Copies the lists.
         *
         * @param progress repair attempts and repairs made
         * @param failures failed occurrences to repair
         * @param givenUp  breakdowns given up
         */
        public RepairState {
            failures = List.copyOf(failures);
            givenUp = List.copyOf(givenUp);
        }
    }

    /**
     * A failed occurrence waiting for repair.
     *
     * @param kind   the breakdown's kind
     * @param node   the serial of the plan that failed
     * @param detail why, in a sentence
     */
    public record Failure(BreakdownKind kind, int node, String detail) { }

    /**
     * A breakdown repair gave up on.
     *
     * @param node the serial of the plan
     * @param kind the breakdown's kind
     * @param why  why it was not repaired
     */
    public record GivenUp(int node, BreakdownKind kind, RepairAttempt.Why why) { }

    /** {@return the snapshot as JSON text} */
    public String toJson() {
        return SnapshotFile.toJson(this);
    }

    /**
     * Writes the snapshot to a file, whole or not at all.
     *
     * @param file where to write
     * @throws InteractionException when it cannot be written
     */
    public void write(Path file) {
        SnapshotFile.write(file, toJson(), InteractionException::new);
    }

    /**
     * Reads a snapshot file.
     *
     * @param file the file {@link #write} wrote
     * @return the snapshot
     * @throws InteractionException naming the file (and line) when it is missing or not a dialogue snapshot of this version
     */
    public static InteractionSnapshot read(Path file) {
        return parse(file.toString(), SnapshotFile.read(file, InteractionException::new));
    }

    /**
     * Reads a snapshot from its JSON text.
     *
     * @param name the file name for messages
     * @param json what {@link #toJson()} gave
     * @return the snapshot
     * @throws InteractionException naming the file (and line) when the text is not a dialogue snapshot of this version
     */
    public static InteractionSnapshot parse(String name, String json) {
        InteractionSnapshot s = SnapshotFile.parse(name, json, FORMAT, VERSION, InteractionSnapshot.class, InteractionException::new);
        if (s.engine() == null || s.world() == null || s.models() == null) {
            throw new InteractionException(name + ": the snapshot is incomplete (models, engine and world are needed)");
        }
        return s;
    }
}
