package org.reknit.experiment;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;

/**
 * Every shape docs/EVALUATION.md runs must load under the loader's default limits: once the input limits
 * refused the 3x4x5 and 2x5x6 models (more than 1,000 fluents) and every trial of them became an error.
 */
class EvaluationShapesLoadTest {
    @ParameterizedTest
    @ValueSource(strings = {"3x3x3", "1x5x4", "3x4x5", "2x5x6"})
    void theGeneratedModelOfEachEvaluatedShapeLoadsUnderTheDefaultLimits(String shape) {
        GeneratedTrial trial = new SyntheticModelGenerator().generate(Shape.parse(shape), 1.0, 0, 1);
        LoadResult loaded = new ModelLoader().loadString(trial.name() + ".xml", trial.modelXml());
        assertTrue(loaded.ok(), () -> shape + ": " + loaded.errors());
    }
}
