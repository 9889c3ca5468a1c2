package org.reknit.engine;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.function.Function;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

/**
 * The file side of a snapshot whose tree is an {@link EngineState} (a session's, a dialogue's): JSON written
 * whole or not at all, read back with its {@code format} and {@code version} checked before anything else, so
 * that another file is refused with a message naming it. Failures are thrown as the snapshot's own exception,
 * made by the {@code refusal} each method takes from a message.
 */
public final class SnapshotFile {
    /** Jackson as every snapshot uses it: indented, and a missing number is an error, not a zero. */
    public static final ObjectMapper JSON = new ObjectMapper()
            .enable(SerializationFeature.INDENT_OUTPUT)
            .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES);

    private SnapshotFile() { }

    /**
     * A snapshot record as JSON text.
     *
     * @param snapshot the record
     * @return its JSON
     */
    public static String toJson(Object snapshot) {
        try {
            return JSON.writeValueAsString(snapshot);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("a snapshot could not be written as JSON", e);
        }
    }

    /**
     * Writes the text to a file, whole or not at all (a temporary file beside it is moved into place).
     *
     * @param file    where to write
     * @param json    the text
     * @param refusal makes the exception thrown from a message naming the file
     */
    public static void write(Path file, String json, Function<String, ? extends RuntimeException> refusal) {
        Path parent = file.toAbsolutePath().getParent();
        Path temporary = null;
        try {
            temporary = Files.createTempFile(parent, ".reknit-snapshot", ".tmp");
            Files.writeString(temporary, json, StandardCharsets.UTF_8);
            Files.move(temporary, file, StandardCopyOption.REPLACE_EXISTING);
        } catch (IOException e) {
            throw refusal.apply(file + ": the snapshot could not be written: " + e.getMessage());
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
     * Reads a snapshot file's text.
     *
     * @param file    the file
     * @param refusal makes the exception thrown, from a message naming the file, when it is missing or unreadable
     * @return its text
     */
    public static String read(Path file, Function<String, ? extends RuntimeException> refusal) {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw refusal.apply(file + ": no such file");
        } catch (IOException | java.io.UncheckedIOException e) {
            throw refusal.apply(file + ": cannot read the snapshot: " + e.getMessage());
        }
    }

    /**
     * Parses snapshot text into a record, refusing another format or version first.
     *
     * @param name    the file name for messages
     * @param json    the text
     * @param format  the {@code format} the text must have
     * @param version the {@code version} it must have
     * @param type    the record
     * @param refusal makes the exception thrown, from a message naming the file (and line), when the text is not
     *                such a snapshot
     * @param <T>     the record's type
     * @return the record
     */
    public static <T> T parse(String name, String json, String format, int version, Class<T> type,
                              Function<String, ? extends RuntimeException> refusal) {
        JsonNode tree;
        try {
            tree = JSON.readTree(json);
        } catch (JsonProcessingException e) {
            throw refusal.apply(name + where(e.getLocation()) + ": not JSON: " + e.getOriginalMessage());
        }
        if (tree == null || !tree.isObject() || !format.equals(tree.path("format").asText(null))) {
            throw refusal.apply(name + ": not a Reknit " + format.replace("reknit-", "").replace('-', ' ')
                    + " (no \"format\": \"" + format + "\")");
        }
        if (tree.path("version").asInt(-1) != version) {
            throw refusal.apply(name + ": a snapshot of format version " + tree.path("version") + "; this Reknit reads version " + version);
        }
        try {
            return JSON.treeToValue(tree, type);
        } catch (JsonProcessingException e) {
            throw refusal.apply(name + ": not a valid snapshot: " + firstLine(e.getOriginalMessage()));
        } catch (IllegalArgumentException | NullPointerException e) {
            throw refusal.apply(name + ": not a valid snapshot: " + e.getMessage());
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
