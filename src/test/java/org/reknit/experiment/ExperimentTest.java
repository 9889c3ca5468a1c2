package org.reknit.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ExperimentTest {
    private static final List<Shape> SHAPES = List.of(Shape.parse("2x2x2"), Shape.parse("1x3x2"));
    private static final List<Double> LEVELS = List.of(0.0, 0.5, 1.0);

    @BeforeEach
    void reset() {
        FakeTrialRunner.reset();
    }

    private static ExperimentConfig config(int trials, int threads, Path models) {
        return new ExperimentConfig(SHAPES, LEVELS, trials, 7L, ExperimentBounds.DEFAULT, threads, models);
    }

    @Test
    void everyTrialRunsOnceInAFixedOrderWithOneRunnerPerThread() {
        ExperimentResults results = new Experiment(config(6, 3, null), () -> new FakeTrialRunner(-1), TrialProgress.NONE).run();
        assertEquals(2 * 3 * 6, results.records().size());
        int i = 0;
        for (Shape shape : SHAPES) {
            for (double level : LEVELS) {
                for (int t = 0; t < 6; t++) {
                    TrialRecord r = results.records().get(i++);
                    assertEquals(shape, r.shape());
                    assertEquals(level, r.level());
                    assertEquals(t, r.trialIndex());
                    assertEquals(TrialSeeds.seed(7L, shape, t), r.seed());
                    assertNull(r.outcome().error());
                }
            }
        }
        assertEquals(3, FakeTrialRunner.CREATED.get());
        assertEquals(3, FakeTrialRunner.CLOSED.get());
        assertEquals(6, results.aggregates().size());
    }

    @Test
    void resultsDoNotDependOnTheNumberOfThreads() {
        ExperimentResults one = new Experiment(config(5, 1, null), () -> new FakeTrialRunner(-1), TrialProgress.NONE).run();
        ExperimentResults four = new Experiment(config(5, 4, null), () -> new FakeTrialRunner(-1), TrialProgress.NONE).run();
        assertEquals(withoutWallTime(ResultsCsv.trials(one.records())), withoutWallTime(ResultsCsv.trials(four.records())));
        for (int p = 0; p < one.aggregates().size(); p++) {
            assertEquals(one.aggregates().get(p).repairShare(), four.aggregates().get(p).repairShare());
        }
    }

    @Test
    void aFailingTrialIsRecordedAndTheOthersGoOn() {
        ExperimentResults results = new Experiment(config(4, 2, null), () -> new FakeTrialRunner(2), TrialProgress.NONE).run();
        long failed = results.records().stream().filter(r -> r.outcome().error() != null).count();
        assertEquals(SHAPES.size() * LEVELS.size(), failed);
        TrialRecord bad = results.records().get(2);
        assertTrue(bad.outcome().error().contains("boom in trial-2"), bad.outcome().error());
        for (Aggregate a : results.aggregates()) assertEquals(1, a.errors());
    }

    @Test
    void aRunnerThatCannotBeCreatedStopsTheExperiment() {
        Experiment experiment = new Experiment(config(3, 2, null), () -> {
            throw new UnsupportedOperationException("repair layer not wired yet");
        }, TrialProgress.NONE);
        UnsupportedOperationException e = assertThrows(UnsupportedOperationException.class, experiment::run);
        assertEquals("repair layer not wired yet", e.getMessage());
    }

    @Test
    void theFakeRepairShareRisesWithTheLevel() {
        ExperimentResults results = new Experiment(config(40, 2, null), () -> new FakeTrialRunner(-1), TrialProgress.NONE).run();
        Aggregate low = results.aggregates().get(0);
        Aggregate high = results.aggregates().get(2);
        assertEquals(0.0, low.repairShare(), 0);
        assertEquals(1.0, high.repairShare(), 0);
        assertEquals(40, high.breakdowns());
    }

    @Test
    void modelsAreWrittenPerPointWhenAsked(@TempDir Path dir) throws Exception {
        new Experiment(config(2, 2, dir.resolve("models")), () -> new FakeTrialRunner(-1), TrialProgress.NONE).run();
        Path point = dir.resolve("models").resolve("2x2x2").resolve("p0.5");
        assertTrue(Files.exists(point.resolve("trial-1.xml")));
        assertTrue(Files.exists(point.resolve("trial-1.scenario.json")));
        GeneratedTrial expected = new SyntheticModelGenerator().generate(Shape.parse("2x2x2"), 0.5, 1, 7L);
        assertEquals(expected.modelXml(), Files.readString(point.resolve("trial-1.xml")));
        assertFalse(Files.exists(dir.resolve("models").resolve("2x2x2").resolve("p0.5").resolve("trial-2.xml")));
    }

    @Test
    void resultFilesAreAllWritten(@TempDir Path dir) throws Exception {
        ExperimentResults results = new Experiment(config(3, 2, null), () -> new FakeTrialRunner(-1), TrialProgress.NONE).run();
        List<Path> files = ResultFiles.write(dir, results);
        assertEquals(6, files.size());
        for (Path f : files) assertTrue(Files.size(f) > 0, f.toString());
        List<String> trials = Files.readAllLines(dir.resolve(ResultFiles.TRIALS_CSV));
        assertEquals(1 + 2 * 3 * 3, trials.size());
        List<String> points = Files.readAllLines(dir.resolve(ResultFiles.AGGREGATES_CSV));
        assertEquals(1 + 6, points.size());
        var json = new com.fasterxml.jackson.databind.ObjectMapper().readTree(dir.resolve(ResultFiles.RESULTS_JSON).toFile());
        assertEquals(18, json.get("trials").size());
        assertEquals(6, json.get("aggregates").size());
        assertEquals("2x2x2", json.get("config").get("shapes").get(0).asText());
        assertTrue(json.get("aggregates").get(0).get("repairShare").isNumber());
    }

    private static String withoutWallTime(String csv) {
        StringBuilder out = new StringBuilder();
        for (String line : csv.split("\n")) {
            String[] f = line.split(",", -1);
            f[18] = "";
            out.append(String.join(",", f)).append('\n');
        }
        return out.toString();
    }
}
