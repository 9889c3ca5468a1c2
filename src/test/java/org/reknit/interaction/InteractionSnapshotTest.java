package org.reknit.interaction;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;

/**
 * An interaction's snapshot through the API: what it keeps (the proposal, the focus, the turns, identity of the
 * world's objects) and what it refuses with a message (a run-time function, changed models, another file).
 */
class InteractionSnapshotTest {
    private static final Path ERRAND = Path.of("models/errand.xml");

    private static LoadResult errand() {
        return new ModelLoader().load(List.of(ERRAND));
    }

    @Test
    void aRestoredDialogueKeepsTheProposalTheFocusAndTheTurns(@TempDir Path dir) {
        Path file = dir.resolve("errand.dialogue.json");
        String focus;
        try (Interaction i = Interaction.open(errand(), InteractionOptions.sandboxed().withSnapshots(true))) {
            i.task("Deliver", Map.of("door", new Interaction.Js("world.door")));
            assertInstanceOf(Reply.Advice.ProposeExecute.class, i.next().advice().orElseThrow());
            focus = i.focus().path();
            assertEquals(2, i.turnsTaken());
            i.snapshot().write(file);
        }
        try (Interaction r = Interaction.restore(errand(), InteractionSnapshot.read(file), InteractionOptions.sandboxed())) {
            assertEquals(2, r.turnsTaken());
            assertEquals(focus, r.focus().path());
            assertEquals("Fetch", r.proposed().taskId(), "the proposal waits for its answer");
            assertEquals(Turn.Kind.ACCEPTED, r.yes().kind(), "so yes accepts it");
            assertEquals(3, r.turnsTaken());
            assertEquals(Boolean.TRUE, r.runtime().toJava(r.eval("$Deliver.door === world.door")),
                    "the goal's slot is the world's own object");
        }
    }

    @Test
    void snapshotsAreAskedForWhenOpeningAndARestoredDialogueHasThem(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("errand.dialogue.json");
        try (Interaction i = Interaction.open(errand(), InteractionOptions.sandboxed())) {
            IllegalStateException e = assertThrows(IllegalStateException.class, i::snapshot);
            assertTrue(e.getMessage().contains("InteractionOptions.withSnapshots(true)"), e.getMessage());
            assertEquals(false, ((org.reknit.script.GraalScriptRuntime) i.runtime()).keepsWorld(),
                    "nothing is captured or walked for a snapshot");
        }
        try (Interaction i = Interaction.open(errand(), InteractionOptions.sandboxed().withSnapshots(true))) {
            i.snapshot().write(file);
        }
        try (Interaction r = Interaction.restore(errand(), InteractionSnapshot.read(file), InteractionOptions.sandboxed())) {
            assertTrue(r.snapshot().toJson().contains("\"turnsTaken\""), "a restored dialogue can be snapshot again");
        }
    }

    @Test
    void aFunctionMadeInTheDialogueIsRefusedByItsPath() {
        try (Interaction i = Interaction.open(errand(), InteractionOptions.sandboxed().withSnapshots(true))) {
            i.eval("world.door.knock = function () { return 'knock'; }");
            InteractionException e = assertThrows(InteractionException.class, i::snapshot);
            assertTrue(e.getMessage().contains("world.door.knock is a function made after the init scripts ran"), e.getMessage());
        }
    }

    @Test
    void changedModelsAndOtherFilesAreRefused(@TempDir Path dir) throws IOException {
        InteractionSnapshot snapshot;
        try (Interaction i = Interaction.open(errand(), InteractionOptions.sandboxed().withSnapshots(true))) {
            i.task("Deliver", Map.of("door", new Interaction.Js("world.door")));
            snapshot = i.snapshot();
        }
        Path changed = dir.resolve("errand.xml");
        Files.writeString(changed, Files.readString(ERRAND).replace("<!--", "<!-- changed"));
        LoadResult other = new ModelLoader().load(List.of(changed));
        InteractionException e = assertThrows(InteractionException.class,
                () -> Interaction.restore(other, snapshot, InteractionOptions.sandboxed()));
        assertTrue(e.getMessage().startsWith(changed + ": the model is not the one the snapshot belongs to"), e.getMessage());
        Path notOne = dir.resolve("x.json");
        Files.writeString(notOne, "{\"format\": \"reknit-session-snapshot\", \"version\": 1}");
        InteractionException wrong = assertThrows(InteractionException.class, () -> InteractionSnapshot.read(notOne));
        assertEquals(notOne + ": not a Reknit interaction snapshot (no \"format\": \"reknit-interaction-snapshot\")", wrong.getMessage());
    }
}
