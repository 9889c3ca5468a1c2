package org.reknit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.cli.ValidateCommandTest.Run;

/** {@code reknit run --save-at N FILE} and {@code reknit resume FILE}: the same report as the whole run; clear refusals. */
class ResumeCommandTest {
    private static final String DOOR = "models/door.xml";
    private static final String NESTED = "models/door-nested.scenario.json";
    private static final ObjectMapper JSON = new ObjectMapper();

    private static JsonNode withoutTimes(String report) throws Exception {
        ObjectNode tree = (ObjectNode) JSON.readTree(report);
        tree.remove("timing");
        for (JsonNode b : tree.path("breakdowns")) {
            ((ObjectNode) b.get("planner")).put("micros", 0);
            for (JsonNode c : b.get("planner").path("perCall")) ((ObjectNode) c).put("micros", 0);
        }
        return tree;
    }

    @Test
    void saveAtThenResumeGivesTheWholeRunsReportAndExitCode(@TempDir Path dir) throws Exception {
        Run whole = ValidateCommandTest.reknit("run", DOOR, "--scenario", NESTED, "--json");
        Path file = dir.resolve("s.json");
        Run saved = ValidateCommandTest.reknit("run", DOOR, "--scenario", NESTED, "--json", "--save-at", "6", file.toString());
        assertEquals(0, saved.exit(), saved.err());
        JsonNode said = JSON.readTree(saved.out());
        assertEquals(file.toString(), said.get("saved").asText());
        assertEquals(6, said.get("stepsTaken").asInt());
        assertTrue(Files.exists(file));
        Run resumed = ValidateCommandTest.reknit("resume", file.toString(), "--json");
        assertEquals(whole.exit(), resumed.exit(), resumed.err());
        assertEquals(withoutTimes(whole.out()), withoutTimes(resumed.out()));
    }

    @Test
    void resumeGoesOnWithTheSavedRunsBudgetAndWhatItSpent(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("s.json");
        Run saved = ValidateCommandTest.reknit("run", DOOR, "--scenario", NESTED, "--json", "--max-run-ms", "123456",
                "--max-script-total-ms", "65432", "--save-at", "3", file.toString());
        assertEquals(0, saved.exit(), saved.err());
        JsonNode budget = JSON.readTree(Files.readString(file)).get("budget");
        assertEquals(123456, budget.get("wallLimitMillis").asLong());
        assertEquals(65432, budget.get("scriptLimitMillis").asLong());
        // As if the scripts had spent the whole script budget before the snapshot: the resumed run has none left.
        Files.writeString(file, Files.readString(file).replaceAll("\"scriptUsedMillis\" : \\d+", "\"scriptUsedMillis\" : 65432"));
        Run resumed = ValidateCommandTest.reknit("resume", file.toString(), "--json");
        assertEquals(1, resumed.exit(), resumed.out() + resumed.err());
        assertEquals("SCRIPT_TIME", JSON.readTree(resumed.out()).get("stoppedBy").asText(), resumed.out());
    }

    @Test
    void resumeKeepsTheSavedRunsBoundOfOneScriptCall(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("s.json");
        Run saved = ValidateCommandTest.reknit("run", DOOR, "--scenario", NESTED, "--script-timeout-ms", "4321",
                "--save-at", "3", file.toString());
        assertEquals(0, saved.exit(), saved.err());
        String text = Files.readString(file);
        assertEquals(4321, JSON.readTree(text).get("budget").get("scriptCallMillis").asLong(), text);
        org.reknit.api.SessionSnapshot snapshot = org.reknit.api.SessionSnapshot.parse("s.json", text);
        assertEquals(java.time.Duration.ofMillis(4321), ResumeCommand.optionsOf(snapshot, false).scriptTimeout());
        // A snapshot written before the bound was kept resumes with the default bound.
        String older = text.replaceAll(",\\s*\"scriptCallMillis\" : \\d+", "");
        assertFalse(older.contains("scriptCallMillis"), older);
        assertEquals(org.reknit.api.RunOptions.defaults().scriptTimeout(),
                ResumeCommand.optionsOf(org.reknit.api.SessionSnapshot.parse("older.json", older), false).scriptTimeout());
        Run resumed = ValidateCommandTest.reknit("resume", file.toString());
        assertEquals(0, resumed.exit(), resumed.err());
    }

    @Test
    void theTextTraceSaysWhereTheSnapshotIsAndResumeEndsAsRunDoes(@TempDir Path dir) {
        Path file = dir.resolve("door.snapshot.json");
        Run saved = ValidateCommandTest.reknit("run", DOOR, "--scenario", "models/door.scenario.json", "--save-at", "3", file.toString());
        assertEquals(0, saved.exit(), saved.err());
        assertTrue(saved.out().contains("saved: the session after 3 engine steps is in " + file + "; go on with: reknit resume " + file),
                saved.out());
        Run resumed = ValidateCommandTest.reknit("resume", file.toString());
        assertEquals(0, resumed.exit(), resumed.err());
        assertTrue(resumed.out().contains("outcome: succeeded"), resumed.out());
        assertTrue(resumed.out().contains("executed: Pickup, Unlock, Open, Unlock, Open, Walkthrough, Putdown"), resumed.out());
    }

    @Test
    void aRunThatEndsBeforeTheStepWritesNothing(@TempDir Path dir) {
        Path file = dir.resolve("never.json");
        Run r = ValidateCommandTest.reknit("run", DOOR, "--scenario", "models/door.scenario.json", "--save-at", "100000", file.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.err().contains("before step 100000: no snapshot was written"), r.err());
        assertFalse(Files.exists(file));
    }

    @Test
    void badSnapshotsAreBadInputWithoutAStackTrace(@TempDir Path dir) throws Exception {
        Path missing = dir.resolve("missing.json");
        Run none = ValidateCommandTest.reknit("resume", missing.toString());
        assertEquals(2, none.exit());
        assertEquals("reknit resume: " + missing + ": no such file", none.err().strip());
        Path corrupt = dir.resolve("corrupt.json");
        Files.writeString(corrupt, "{ \"format\": \"reknit-session-snapshot\", ");
        Run bad = ValidateCommandTest.reknit("resume", corrupt.toString());
        assertEquals(2, bad.exit());
        assertTrue(bad.err().startsWith("reknit resume: " + corrupt + ":1:"), bad.err());
        assertFalse(bad.err().contains("\tat "), bad.err());
        // The snapshot of door.xml resumed on another model: refused by its digest.
        Path file = dir.resolve("s.json");
        assertEquals(0, ValidateCommandTest.reknit("run", DOOR, "--scenario", NESTED, "--save-at", "2", file.toString()).exit());
        Run other = ValidateCommandTest.reknit("resume", file.toString(), "models/plain.xml");
        assertEquals(2, other.exit());
        assertTrue(other.err().contains("models/plain.xml: the model is not the one the snapshot belongs to (models/door.xml, SHA-256 "),
                other.err());
        Run badN = ValidateCommandTest.reknit("run", DOOR, "--scenario", NESTED, "--save-at", "x", file.toString());
        assertEquals(2, badN.exit());
        assertTrue(badN.err().contains("--save-at N FILE: N must be a number of engine steps"), badN.err());
    }
}
