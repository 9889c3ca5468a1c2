package org.reknit.api;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioParser;

/** A snapshot written by this JVM, restored and finished by another; and the refusals of a restore. */
class SnapshotAcrossJvmsTest {
    private static final Path DOOR = Path.of("models/door.xml");
    private static final Path SCENARIO = Path.of("models/door-nested.scenario.json");

    @Test
    void anotherJvmFinishesTheRunWithTheSameReport(@TempDir Path dir) throws Exception {
        Scenario scenario = ScenarioParser.parse(SCENARIO);
        String expected;
        try (Session whole = Session.open(new ModelLoader().load(DOOR), scenario, RunOptions.defaults().withSnapshots(true))) {
            expected = SnapshotReplay.comparable(whole.run()).toString();
        }
        Path file = dir.resolve("door.snapshot.json");
        try (Session first = Session.open(new ModelLoader().load(DOOR), scenario, RunOptions.defaults().withSnapshots(true))) {
            assertTrue(first.runSteps(7).isEmpty());
            first.snapshot().write(file);
        }
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"),
                "-Dpolyglot.engine.WarnInterpreterOnly=false", ResumeInAnotherJvm.class.getName(), file.toString(),
                DOOR.toString()).redirectError(ProcessBuilder.Redirect.INHERIT).start();
        byte[] out = p.getInputStream().readAllBytes();
        assertTrue(p.waitFor(240, TimeUnit.SECONDS), "the second JVM ended");
        assertEquals(0, p.exitValue());
        assertEquals(expected, new String(out, StandardCharsets.UTF_8).strip());
    }

    @Test
    void aChangedModelIsRefusedByName(@TempDir Path dir) throws IOException {
        SessionSnapshot snapshot;
        try (Session first = Session.open(new ModelLoader().load(DOOR), ScenarioParser.parse(SCENARIO), RunOptions.defaults().withSnapshots(true))) {
            first.runSteps(3);
            snapshot = first.snapshot();
        }
        Path changed = dir.resolve("door.xml");
        Files.writeString(changed, Files.readString(DOOR).replace("<!--", "<!-- changed"));
        LoadResult other = new ModelLoader().load(changed);
        assertTrue(other.ok());
        SnapshotException e = assertThrows(SnapshotException.class, () -> Session.restore(other, snapshot, RunOptions.defaults()));
        assertTrue(e.getMessage().startsWith(changed + ": the model is not the one the snapshot belongs to (models/door.xml, SHA-256 "),
                e.getMessage());
        LoadResult two = new ModelLoader().load(List.of(DOOR, Path.of("models/plain.xml")));
        SnapshotException count = assertThrows(SnapshotException.class, () -> Session.restore(two, snapshot, RunOptions.defaults()));
        assertEquals("the snapshot belongs to 1 model file(s) (models/door.xml); 2 were loaded", count.getMessage());
    }

    @Test
    void aFileThatIsNotASnapshotIsRefusedWithItsName(@TempDir Path dir) throws IOException {
        Path missing = dir.resolve("none.json");
        assertEquals(missing + ": no such file", assertThrows(SnapshotException.class, () -> SessionSnapshot.read(missing)).getMessage());
        Path broken = dir.resolve("broken.json");
        Files.writeString(broken, "{\n  \"format\": ");
        assertTrue(assertThrows(SnapshotException.class, () -> SessionSnapshot.read(broken)).getMessage()
                .startsWith(broken + ":2:"));
        Path other = dir.resolve("other.json");
        Files.writeString(other, "{\"outcome\": \"succeeded\"}");
        assertEquals(other + ": not a Reknit session snapshot (no \"format\": \"reknit-session-snapshot\")",
                assertThrows(SnapshotException.class, () -> SessionSnapshot.read(other)).getMessage());
        Path future = dir.resolve("future.json");
        Files.writeString(future, "{\"format\": \"reknit-session-snapshot\", \"version\": 9}");
        assertEquals(future + ": a snapshot of format version 9; this Reknit reads version 1",
                assertThrows(SnapshotException.class, () -> SessionSnapshot.read(future)).getMessage());
    }

    @Test
    void aFunctionMadeAtRunTimeIsRefusedWithItsPath() {
        LoadResult loaded = new ModelLoader().load(DOOR);
        Scenario scenario = ScenarioParser.parse("<test>", """
                { "goal": "Transport", "inputs": { "item": "world.box", "door": "world.door1" },
                  "events": [ { "label": "hook", "atStep": 1, "script": "world.door1.onOpen = function () {};" } ] }
                """);
        try (Session s = Session.open(loaded, scenario, RunOptions.defaults().withSnapshots(true))) {
            s.runSteps(4);
            SnapshotException e = assertThrows(SnapshotException.class, s::snapshot);
            assertEquals("the session cannot be snapshot: world.door1.onOpen is a function made after the init scripts ran"
                    + " (a snapshot keeps data, the init scripts' objects and functions, and built-ins; docs/SESSIONS.md)",
                    e.getMessage());
        }
    }
}
