package org.reknit.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.cli.ExperimentCommand;
import org.reknit.cli.Main;
import picocli.CommandLine;

/** {@code reknit plot}: the results of several runs drawn in one figure, and bad inputs named. */
class PlotCommandTest {
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int reknit(String... args) {
        return Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
    }

    private static void experiment(Path dir, String shapes) {
        CommandLine cli = new CommandLine(new ExperimentCommand(() -> () -> new FakeTrialRunner(-1), () -> TrialProgress.NONE));
        cli.setOut(new PrintWriter(new StringWriter(), true));
        int code = cli.execute("--shapes", shapes, "--levels", "0,0.5,1", "--trials", "4", "--out", dir.toString());
        assertEquals(0, code);
    }

    @Test
    void theAggregatesReadBackAreTheOnesWritten(@TempDir Path dir) throws Exception {
        experiment(dir, "2x2x2,1x3x2");
        List<Aggregate> read = ResultsJson.aggregates(Files.readString(dir.resolve("results.json")));
        String summary = Files.readString(dir.resolve("summary.md"));
        assertEquals(6, read.size());
        assertEquals(summary, SummaryTable.markdown(read), "the table drawn from the file is the run's own");
        assertEquals(Files.readString(dir.resolve(Figures.REPAIR_RATE_FILE)), Figures.repairRate(read));
    }

    @Test
    void runsOfDifferentSizesMakeOneFigure(@TempDir Path dir) throws Exception {
        experiment(dir.resolve("small"), "2x2x2");
        experiment(dir.resolve("large"), "1x3x2");
        int code = reknit("plot", dir.resolve("small").toString(), dir.resolve("large/results.json").toString(),
                "--out", dir.resolve("all").toString());
        assertEquals(0, code, err.toString());
        String figure = Files.readString(dir.resolve("all").resolve(Figures.REPAIR_RATE_FILE));
        assertTrue(figure.contains("2x2x2") && figure.contains("1x3x2"), figure);
        String table = Files.readString(dir.resolve("all/summary.md"));
        assertEquals(2 + 6, table.lines().count(), table);
        assertTrue(out.toString().contains("6 points from 2 runs"), out.toString());
    }

    @Test
    void aMissingOrBrokenResultsFileIsNamedWithExit2(@TempDir Path dir) throws Exception {
        assertEquals(2, reknit("plot", dir.resolve("nothing").toString(), "--out", dir.resolve("o").toString()));
        assertTrue(err.toString().contains("nothing: no such file"), err.toString());
        Path broken = dir.resolve("broken.json");
        Files.writeString(broken, "{\"aggregates\": [{\"shape\": \"2x2x2\"}]}");
        assertEquals(2, reknit("plot", broken.toString(), "--out", dir.resolve("o").toString()));
        assertTrue(err.toString().contains("broken.json: aggregate 1: no \"level\""), err.toString());
        Files.writeString(broken, "not json");
        assertEquals(2, reknit("plot", broken.toString(), "--out", dir.resolve("o").toString()));
        assertTrue(err.toString().contains("broken.json: not JSON"), err.toString());
        assertFalse(err.toString().contains("at org."), "no stack trace");
        assertFalse(Files.exists(dir.resolve("o")), "nothing half-done");
    }

    @Test
    void aPointGivenTwiceIsRefused(@TempDir Path dir) {
        experiment(dir.resolve("a"), "2x2x2");
        assertEquals(2, reknit("plot", dir.resolve("a").toString(), dir.resolve("a").toString(), "--out",
                dir.resolve("o").toString()));
        assertTrue(err.toString().contains("2x2x2 at p = 0.0 is also in"), err.toString());
    }
}
