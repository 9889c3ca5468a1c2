package org.reknit.experiment;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.reknit.api.RunOptions;
import org.reknit.api.SnapshotReplay;
import org.reknit.model.load.ModelLoader;
import org.reknit.scenario.ScenarioParser;

/** The snapshot property (SnapshotPropertyTest) on generated models of the experiment, disturbed at both ends of the scale. */
class GeneratedModelsSnapshotTest {
    private static final Shape SHAPE = Shape.parse("2x2x3");

    @TestFactory
    Stream<DynamicTest> everyStepOfGeneratedTrials() {
        SyntheticModelGenerator generator = new SyntheticModelGenerator();
        List<DynamicTest> tests = new ArrayList<>();
        for (long seed = 1; seed <= 3; seed++) {
            for (double level : new double[] {0, 1}) {
                GeneratedTrial t = generator.generate(SHAPE, level, 0, seed);
                tests.add(DynamicTest.dynamicTest(t.name(), () -> {
                    long steps = SnapshotReplay.check(() -> new ModelLoader().loadString(t.name() + ".xml", t.modelXml()),
                            ScenarioParser.parse(t.name() + ".scenario.json", t.scenarioJson()), RunOptions.defaults(),
                            t.name(), 1);
                    assertTrue(steps > 3, t.name() + " takes steps");
                }));
            }
        }
        return tests.stream();
    }
}
