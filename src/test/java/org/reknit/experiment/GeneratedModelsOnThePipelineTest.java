package org.reknit.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** Generated trials on the real loader, engine, JavaScript and planner (through {@link TrialRunners#pipeline}). */
class GeneratedModelsOnThePipelineTest {
    private static final Shape SHAPE = Shape.parse("3x3x3");
    private static final ExperimentBounds BOUNDS = new ExperimentBounds(6, 5_000, 2_000, 10);
    private final SyntheticModelGenerator generator = new SyntheticModelGenerator();

    private static GeneratedTrial undisturbed(GeneratedTrial t) {
        return new GeneratedTrial(t.shape(), t.level(), t.trialIndex(), t.seed(), t.goalTaskId(), t.modelXml(),
                t.undisturbedScenarioJson(), t.undisturbedScenarioJson(), t.disturbance(), t.taskCount(),
                t.primitiveCount(), t.operatorCount());
    }

    @Test
    void undisturbedModelsSucceedOnTheEngine() {
        try (TrialRunner runner = TrialRunners.pipeline().get()) {
            for (int trial = 0; trial < 3; trial++) {
                TrialOutcome o = runner.run(undisturbed(generator.generate(SHAPE, 1.0, trial, 1L)), BOUNDS);
                assertNull(o.error());
                assertEquals(TrialBreakdown.NONE, o.breakdown(), "trial " + trial);
                assertTrue(o.goalSucceeded(), "trial " + trial);
            }
        }
    }

    @Test
    void theEngineBreaksAsIntendedAndOnlySymbolicKnowledgeRepairs() {
        int repairedAtOne = 0;
        try (TrialRunner runner = TrialRunners.pipeline().get()) {
            for (int trial = 0; trial < 6; trial++) {
                for (double level : new double[] {0, 1}) {
                    GeneratedTrial t = generator.generate(SHAPE, level, trial, 1L);
                    TrialOutcome o = runner.run(t, BOUNDS);
                    String where = t.name() + " p=" + level + " " + t.disturbance();
                    assertNull(o.error(), where);
                    assertEquals(t.intendedKind(), o.breakdown(), where);
                    if (level == 0) {
                        assertFalse(o.repaired(), where);
                        assertEquals(0, o.candidates(), "no twins, no candidate goals: " + where);
                    } else if (o.repaired()) {
                        repairedAtOne++;
                        assertTrue(o.planLength() >= 1, where);
                    }
                }
            }
        }
        assertTrue(repairedAtOne > 0, "full symbolic knowledge repairs some breakdowns");
    }
}
