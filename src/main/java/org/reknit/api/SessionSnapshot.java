package org.reknit.api;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

import org.reknit.engine.EngineState;
import org.reknit.repair.Repairer;
import org.reknit.scenario.Scenario;

/**
 * The whole state of a {@link Session} between two steps, as JSON (docs/SESSIONS.md, "Snapshot and restore"):
 * the models it belongs to (each named by the SHA-256 of its text), the scenario, the task tree, the JavaScript
 * world, the repair bookkeeping, the scenario's progress and what the report has gathered so far.
 * {@link Session#restore} goes on from it in a fresh session, in this JVM or another, without running a grounding
 * script or a scenario event again.
 *
 * @param format          always {@link #FORMAT}, so that another JSON file is refused at once
 * @param version         the format's version ({@link #VERSION}); another is refused
 * @param models          the models, in load order, with their digests
 * @param scenario        the scenario the session runs (its goal, inputs, events, turns, repair settings)
 * @param engine          the task tree and the engine's counters
 * @param world           the JavaScript world: the model's globals, the nodes' {@code $this} objects and the
 *                        objects they share, as a table
 * @param repair          repair attempts and repairs made
 * @param eventsRemaining how often each scenario event may still fire, in the scenario's order
 * @param turnsTaken      how many of the scenario's user turns were taken
 * @param stepsTaken      engine steps the session took (through every run and resume)
 * @param executed        the report's primitives so far
 * @param scriptErrors    the report's script errors so far
 * @param breakdowns      the report's breakdowns so far
 */
public record SessionSnapshot(String format, int version, List<ModelDigest> models, Scenario scenario,
                              EngineState engine, JsonNode world, Repairer.Progress repair,
                              List<Integer> eventsRemaining, int turnsTaken, long stepsTaken, List<String> executed,
                              List<String> scriptErrors, List<RunReport.BreakdownReport> breakdowns) {
    /** The value of {@code format}. */
    public static final String FORMAT = "reknit-session-snapshot";
    /** The version this Reknit writes and reads; raised when a field is removed or changes meaning. */
    public static final int VERSION = 1;

    private static final ObjectMapper JSON = new ObjectMapper()
            .enable(SerializationFeature.INDENT_OUTPUT)
            .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES);

    /**
     * Copies the lists, so that a snapshot does not change after it is made.
     *
     * @param format          {@link #FORMAT}
     * @param version         {@link #VERSION}
     * @param models          the models, in load order, with their digests
     * @param scenario        the scenario as the session ran it
     * @param engine          the task tree and the engine's counters
     * @param world           the JavaScript world as a table of objects
     * @param repair          repair attempts and repairs made
     * @param eventsRemaining how often each scenario event may still fire
     * @param turnsTaken      how many user turns were taken
     * @param stepsTaken      engine steps taken
     * @param executed        the report's primitives so far
     * @param scriptErrors    the report's script errors so far
     * @param breakdowns      the report's breakdowns so far
     */
    public SessionSnapshot {
        models = List.copyOf(models);
        eventsRemaining = List.copyOf(eventsRemaining);
        executed = List.copyOf(executed);
        scriptErrors = List.copyOf(scriptErrors);
        breakdowns = List.copyOf(breakdowns);
    }

    /**
     * One model file of the session.
     *
     * @param file   its name when the snapshot was taken
     * @param sha256 the SHA-256 (hex) of its text and companion properties ({@link org.reknit.model.load.LoadResult#digests()})
     */
    public record ModelDigest(String file, String sha256) { }

    /** {@return the snapshot as JSON text} */
    public String toJson() {
        try {
            return JSON.writeValueAsString(this);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("a snapshot could not be written as JSON", e);
        }
    }

    /**
     * Writes the snapshot to a file, whole or not at all (a temporary file beside it is moved into place).
     *
     * @param file where to write
     * @throws SnapshotException when it cannot be written
     */
    public void write(Path file) {
        Path parent = file.toAbsolutePath().getParent();
        Path temporary = null;
        try {
            temporary = Files.createTempFile(parent, ".reknit-snapshot", ".tmp");
            Files.writeString(temporary, toJson(), StandardCharsets.UTF_8);
            Files.move(temporary, file, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        } catch (IOException e) {
            throw new SnapshotException(file + ": the snapshot could not be written: " + e.getMessage());
        } finally {
            if (temporary != null) {
                try {
                    Files.deleteIfExists(temporary);
                } catch (IOException ignored) {
                    // moved already, or the directory went away: nothing is left to clean
                }
            }
        }
    }

    /**
     * Reads a snapshot file.
     *
     * @param file the file {@link #write} wrote
     * @return the snapshot
     * @throws SnapshotException naming the file (and line) when it is missing or not a snapshot of this version
     */
    public static SessionSnapshot read(Path file) {
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new SnapshotException(file + ": no such file");
        } catch (IOException | java.io.UncheckedIOException e) {
            throw new SnapshotException(file + ": cannot read the snapshot: " + e.getMessage());
        }
        return parse(file.toString(), text);
    }

    /**
     * Reads a snapshot from its JSON text.
     *
     * @param name the file name for messages
     * @param json what {@link #toJson()} gave
     * @return the snapshot
     * @throws SnapshotException naming the file (and line) when the text is not a snapshot of this version
     */
    public static SessionSnapshot parse(String name, String json) {
        JsonNode tree;
        try {
            tree = JSON.readTree(json);
        } catch (JsonProcessingException e) {
            throw new SnapshotException(name + where(e.getLocation()) + ": not JSON: " + e.getOriginalMessage());
        }
        if (tree == null || !tree.isObject() || !FORMAT.equals(tree.path("format").asText(null))) {
            throw new SnapshotException(name + ": not a Reknit session snapshot (no \"format\": \"" + FORMAT + "\")");
        }
        if (tree.path("version").asInt(-1) != VERSION) {
            throw new SnapshotException(name + ": a snapshot of format version " + tree.path("version")
                    + "; this Reknit reads version " + VERSION);
        }
        try {
            SessionSnapshot s = JSON.treeToValue(tree, SessionSnapshot.class);
            if (s.engine() == null || s.world() == null || s.scenario() == null || s.repair() == null) {
                throw new SnapshotException(name + ": the snapshot is incomplete (engine, world, scenario and repair are needed)");
            }
            return s;
        } catch (JsonProcessingException e) {
            throw new SnapshotException(name + ": not a valid snapshot: " + firstLine(e.getOriginalMessage()));
        } catch (IllegalArgumentException | NullPointerException e) {
            throw new SnapshotException(name + ": not a valid snapshot: " + e.getMessage());
        }
    }

    private static String where(JsonLocation at) {
        return at == null || at.getLineNr() < 1 ? "" : ":" + at.getLineNr() + ":" + at.getColumnNr();
    }

    private static String firstLine(String message) {
        if (message == null) return "a field has the wrong type";
        int nl = message.indexOf('\n');
        return nl < 0 ? message : message.substring(0, nl);
    }
}
