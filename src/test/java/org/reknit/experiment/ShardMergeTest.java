package org.reknit.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.cli.ExperimentCommand;
import org.reknit.cli.Main;
import picocli.CommandLine;

/** Shards of an experiment run apart and joined by {@code reknit merge} give the files of one run. */
class ShardMergeTest {
    /** Columns that are measured times: they differ between any two runs. */
    private static final Set<String> TIMES = Set.of("repair_ms", "wall_ms", "repair_ms_median", "repair_ms_p95",
            "mean_wall_ms");
    private static final String[] EXPERIMENT = {"--shapes", "1x3x2,2x2x2", "--levels", "0,1", "--trials", "5",
            "--threads", "1"};

    private final StringWriter err = new StringWriter();

    private int experiment(ExperimentCommand command, Path out, String... extra) {
        CommandLine cli = new CommandLine(command);
        cli.setOut(new PrintWriter(new StringWriter(), true));
        cli.setErr(new PrintWriter(err, true));
        List<String> args = new ArrayList<>(Arrays.asList(EXPERIMENT));
        args.addAll(List.of("--out", out.toString()));
        args.addAll(List.of(extra));
        if (!args.contains("--seed")) args.addAll(List.of("--seed", "11"));
        return cli.execute(args.toArray(String[]::new));
    }

    private int merge(String... args) {
        String[] all = new String[args.length + 1];
        all[0] = "merge";
        System.arraycopy(args, 0, all, 1, args.length);
        return Main.run(all, new PrintWriter(new StringWriter(), true), new PrintWriter(err, true));
    }

    @Test
    void fourShardsMergedOnTheRealPipelineEqualOneRunOnEveryOutcomeColumn(@TempDir Path dir) throws IOException {
        assertEquals(0, experiment(new ExperimentCommand(), dir.resolve("whole")), err.toString());
        List<String> shardDirs = new ArrayList<>();
        for (int k = 4; k >= 1; k--) { // out of order on purpose
            Path out = dir.resolve("shard" + k);
            assertEquals(0, experiment(new ExperimentCommand(), out, "--shard", k + "/4"), err.toString());
            shardDirs.add(out.toString());
        }
        assertEquals(2 * 4, rows(dir.resolve("shard1/trials.csv")).size() - 1,
                "shard 1 of 4 holds trials 0 and 4 of each of the 4 points");
        assertEquals(4, rows(dir.resolve("shard2/trials.csv")).size() - 1, "shard 2 of 4 holds trial 1 of each point");
        List<String> args = new ArrayList<>(shardDirs);
        args.addAll(List.of("--out", dir.resolve("merged").toString()));
        assertEquals(0, merge(args.toArray(String[]::new)), err.toString());

        for (String table : List.of(ResultFiles.TRIALS_CSV, ResultFiles.AGGREGATES_CSV)) {
            List<List<String>> whole = withoutTimes(rows(dir.resolve("whole").resolve(table)));
            List<List<String>> merged = withoutTimes(rows(dir.resolve("merged").resolve(table)));
            assertEquals(whole, merged, table);
        }
        assertTrue(rows(dir.resolve("whole/trials.csv")).stream().anyMatch(r -> r.contains("true")),
                "some trial was repaired, so the comparison is not between empty outcomes");
        var json = new com.fasterxml.jackson.databind.ObjectMapper().readTree(dir.resolve("merged/results.json").toFile());
        assertEquals("1/1", json.get("config").get("shard").asText());
        assertEquals(20, json.get("trials").size());
    }

    @Test
    void shardsThatDoNotMakeOneExperimentAreRefusedSayingWhy(@TempDir Path dir) {
        ExperimentCommand fake = new ExperimentCommand(() -> () -> new FakeTrialRunner(-1), () -> TrialProgress.NONE);
        assertEquals(0, experiment(fake, dir.resolve("a"), "--shard", "1/3"));
        assertEquals(0, experiment(new ExperimentCommand(() -> () -> new FakeTrialRunner(-1), () -> TrialProgress.NONE),
                dir.resolve("b"), "--shard", "2/3"));
        assertEquals(0, experiment(new ExperimentCommand(() -> () -> new FakeTrialRunner(-1), () -> TrialProgress.NONE),
                dir.resolve("c"), "--shard", "3/3", "--seed", "12"));
        String a = dir.resolve("a").toString();
        String b = dir.resolve("b").toString();
        String out = dir.resolve("out").toString();

        assertEquals(2, merge(a, b, "--out", out));
        assertTrue(err.toString().contains("shards [3] of 3 are missing"), err.toString());
        assertEquals(2, merge(a, b, a, "--out", out));
        assertTrue(err.toString().contains("shard 1/3 is given twice"), err.toString());
        assertEquals(2, merge(a, b, dir.resolve("c").toString(), "--out", out));
        assertTrue(err.toString().contains("seeds 11 and 12"), err.toString());
        assertEquals(2, merge(a, dir.resolve("nosuch").toString(), "--out", out));
        assertTrue(err.toString().contains("no such file"), err.toString());
        assertFalse(err.toString().contains("at org."), "no stack trace");
        assertFalse(Files.exists(dir.resolve("out")), "nothing written when the shards do not fit");
    }

    @Test
    void aBadShardIsAUsageError(@TempDir Path dir) {
        ExperimentCommand fake = new ExperimentCommand(() -> () -> new FakeTrialRunner(-1), () -> TrialProgress.NONE);
        assertEquals(2, experiment(fake, dir, "--shard", "5/4"));
        assertTrue(err.toString().contains("--shard: shard 5 of 4: K must be between 1 and N"), err.toString());
        assertEquals(2, experiment(new ExperimentCommand(() -> () -> new FakeTrialRunner(-1), () -> TrialProgress.NONE),
                dir, "--shard", "half"));
        assertTrue(err.toString().contains("is not of the form K/N"), err.toString());
    }

    @Test
    void aShardRunsItsShareOfEveryPoint() {
        Shard second = new Shard(2, 4);
        assertTrue(second.includes(1) && second.includes(5) && !second.includes(0) && !second.includes(2));
        int total = 0;
        for (int k = 1; k <= 4; k++) total += new Shard(k, 4).trialsOf(6);
        assertEquals(6, total);
        assertEquals(new Shard(3, 7), Shard.parse(new Shard(3, 7).toString()));
    }

    private static List<List<String>> rows(Path csv) throws IOException {
        List<List<String>> out = new ArrayList<>();
        for (String line : Files.readAllLines(csv)) out.add(List.of(line.split(",", -1)));
        return out;
    }

    private static List<List<String>> withoutTimes(List<List<String>> rows) {
        List<String> header = rows.get(0);
        List<List<String>> out = new ArrayList<>();
        for (List<String> row : rows) {
            List<String> kept = new ArrayList<>();
            for (int i = 0; i < header.size(); i++) if (!TIMES.contains(header.get(i))) kept.add(row.get(i));
            out.add(kept);
        }
        return out;
    }
}
