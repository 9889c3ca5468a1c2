package org.reknit.api;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.reknit.model.SourceLocation;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioParser;

/**
 * The snapshot property on every model and scenario of {@code models/} and on the corpus's autonomous runs:
 * at every step k, k steps, a snapshot (through its JSON text), a restore in a fresh session and the rest give
 * the report of the uninterrupted run (outcome, primitives, breakdowns and their plans, final tree) and its world.
 */
class SnapshotPropertyTest {
    private static final Path MODELS = Path.of("models");
    private static final Path CORPUS = Path.of("../shared/corpus/disco-models");

    /** The model of a scenario: the longest prefix of its name, cut at a '-', that names a model file. */
    private static Path modelOf(Path scenario) {
        String name = scenario.getFileName().toString().replace(".scenario.json", "");
        for (String prefix = name; ; prefix = prefix.substring(0, prefix.lastIndexOf('-'))) {
            Path model = MODELS.resolve(prefix + ".xml");
            if (Files.exists(model)) return model;
            if (prefix.lastIndexOf('-') < 0) throw new IllegalStateException("no model for " + scenario);
        }
    }

    @TestFactory
    Stream<DynamicTest> everyScenarioOfTheModelsFolder() throws IOException {
        List<Path> scenarios;
        try (Stream<Path> s = Files.list(MODELS)) {
            scenarios = s.filter(p -> p.toString().endsWith(".scenario.json")).sorted().toList();
        }
        assertTrue(scenarios.size() >= 10, "the models folder has its scenarios");
        return scenarios.stream().map(scenario -> DynamicTest.dynamicTest(scenario.getFileName().toString(), () -> {
            Path model = modelOf(scenario);
            long steps = SnapshotReplay.check(() -> new ModelLoader().load(model), ScenarioParser.parse(scenario),
                    RunOptions.defaults(), scenario.toString(), 1);
            assertTrue(steps > 0);
        }));
    }

    private record CorpusRun(List<String> files, String goal, Map<String, String> inputs) { }

    private static final List<CorpusRun> CORPUS_RUNS = List.of(
            new CorpusRun(List.of("disco/Disco.xml", "disco/Test.xml"), "Repeating", Map.of()),
            new CorpusRun(List.of("disco/Disco.xml", "disco/Test.xml"), "RepeatingMinMax", Map.of()),
            new CorpusRun(List.of("disco/Disco.xml", "disco/Test.xml"), "RepeatingAll", Map.of()),
            new CorpusRun(List.of("disco/Disco.xml", "disco/Test.xml"), "RepeatingBug", Map.of()),
            new CorpusRun(List.of("disco/Disco.xml", "disco/Test.xml"), "ProceduralA", Map.of()),
            new CorpusRun(List.of("disco/Disco.xml", "disco/Team.xml"), "_Strategy1", Map.of()),
            new CorpusRun(List.of("task/ABC.xml"), "A", Map.of("input1", "1", "input2", "'x'")),
            new CorpusRun(List.of("task/DEF.xml"), "DD", Map.of()),
            new CorpusRun(List.of("task/GHIJ.xml"), "G", Map.of()));

    @TestFactory
    Stream<DynamicTest> theCorpusRunsThatNeedNoUser() {
        assumeTrue(Files.isDirectory(CORPUS), "skipped: the Disco corpus is not at " + CORPUS.toAbsolutePath());
        return CORPUS_RUNS.stream().map(run -> DynamicTest.dynamicTest(run.goal() + " of " + run.files(), () -> {
            List<Path> files = new ArrayList<>();
            for (String f : run.files()) files.add(CORPUS.resolve(f));
            Scenario scenario = new Scenario("<test>", run.goal(), new SourceLocation("<test>", 0, 0), run.inputs(), Map.of(),
                    List.of(), null, null);
            SnapshotReplay.check(() -> loaded(files), scenario, RunOptions.defaults(), run.goal(), 1);
        }));
    }

    private static LoadResult loaded(List<Path> files) {
        LoadResult r = new ModelLoader().load(files);
        assertTrue(r.ok(), () -> r.errors().toString());
        return r;
    }
}
