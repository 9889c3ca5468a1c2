package org.reknit.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.Supplier;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.cli.ExperimentCommand;
import picocli.CommandLine;

class ExperimentCommandTest {
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(ExperimentCommand command, String... args) {
        CommandLine cli = new CommandLine(command);
        cli.setOut(new PrintWriter(out, true));
        cli.setErr(new PrintWriter(err, true));
        return cli.execute(args);
    }

    private static ExperimentCommand withFakeRunner() {
        return new ExperimentCommand(() -> () -> new FakeTrialRunner(-1), () -> TrialProgress.NONE);
    }

    @Test
    void runsWithAFakeRunnerAndWritesResultsAndModels(@TempDir Path dir) throws Exception {
        int code = run(withFakeRunner(), "--shapes", "2x2x2,1x3x2", "--levels", "0,1", "--trials", "3",
                "--seed", "5", "--out", dir.toString(), "--write-models", "--threads", "2", "--max-plan-length", "4",
                "--max-states", "100", "--planner-timeout-ms", "50", "--max-repairs", "3");
        assertEquals(0, code, err.toString());
        assertTrue(Files.exists(dir.resolve("trials.csv")));
        assertTrue(Files.exists(dir.resolve(Figures.REPAIR_RATE_FILE)));
        assertTrue(Files.exists(dir.resolve("models/1x3x2/p1.0/trial-2.xml")));
        String scenario = Files.readString(dir.resolve("models/1x3x2/p1.0/trial-2.scenario.json"));
        assertTrue(scenario.contains("\"maxRepairs\" : 3"), scenario);
        var json = new com.fasterxml.jackson.databind.ObjectMapper().readTree(dir.resolve("results.json").toFile());
        assertEquals(4, json.get("config").get("bounds").get("maxPlanLength").asInt());
        assertEquals(50, json.get("config").get("bounds").get("plannerTimeoutMillis").asInt());
        assertTrue(out.toString().contains("2x2x2"), out.toString());
    }

    @Test
    void outOfMemorySaysHowToGiveItMoreHeapAndExits3(@TempDir Path dir) {
        Supplier<TrialRunner> hungry = () -> (trial, bounds) -> {
            throw new OutOfMemoryError("Java heap space");
        };
        int code = run(new ExperimentCommand(() -> hungry, () -> TrialProgress.NONE),
                "--trials", "1", "--out", dir.toString());
        assertEquals(3, code);
        assertTrue(err.toString().contains("out of memory with a heap of at most"), err.toString());
        assertTrue(err.toString().contains("REKNIT_HEAP="), err.toString());
        assertFalse(err.toString().contains("at org."), "no stack trace");
    }

    @Test
    void withoutTheRepairLayerItSaysSoAndExits3(@TempDir Path dir) {
        Supplier<TrialRunner> unwired = () -> {
            throw new UnsupportedOperationException("repair layer not wired yet");
        };
        int code = run(new ExperimentCommand(() -> unwired, () -> TrialProgress.NONE),
                "--trials", "1", "--out", dir.toString());
        assertEquals(3, code);
        assertTrue(err.toString().contains("repair layer not wired yet"), err.toString());
        assertFalse(err.toString().contains("at org."), "no stack trace");
    }

    @Test
    void badShapeIsAUsageError(@TempDir Path dir) {
        assertEquals(2, run(withFakeRunner(), "--shapes", "3x3", "--out", dir.toString()));
        assertTrue(err.toString().contains("--shapes: shape '3x3' is not of the form RxSxD"), err.toString());
    }

    @Test
    void levelOutsideTheUnitIntervalIsAUsageError(@TempDir Path dir) {
        assertEquals(2, run(withFakeRunner(), "--levels", "0,1.5", "--out", dir.toString()));
        assertTrue(err.toString().contains("each level must be in [0, 1], got 1.5"), err.toString());
    }

    @Test
    void nonNumericOrNonPositiveCountsAreUsageErrors(@TempDir Path dir) {
        assertEquals(2, run(withFakeRunner(), "--trials", "many", "--out", dir.toString()));
        assertEquals(2, run(withFakeRunner(), "--trials", "0", "--out", dir.toString()));
        assertTrue(err.toString().contains("--trials must be at least 1"), err.toString());
        assertEquals(2, run(withFakeRunner(), "--threads", "0", "--out", dir.toString()));
        assertEquals(2, run(withFakeRunner(), "--planner-timeout-ms", "-1", "--out", dir.toString()));
    }

    @Test
    void theOutputDirectoryIsRequired() {
        assertEquals(2, run(withFakeRunner(), "--trials", "1"));
        assertTrue(err.toString().contains("--out"), err.toString());
    }
}
