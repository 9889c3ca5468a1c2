package org.reknit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.experiment.GeneratedTrial;
import org.reknit.experiment.ResultsCsv;
import org.reknit.experiment.Shape;
import org.reknit.experiment.SyntheticModelGenerator;
import org.reknit.experiment.TrialOutcome;
import org.reknit.experiment.TrialRecord;

class PartialTrialsTest {
    @Test
    void eachTrialIsOnDiskAsSoonAsItIsAppended(@TempDir Path dir) throws Exception {
        GeneratedTrial trial = new SyntheticModelGenerator().generate(Shape.parse("1x2x1"), 1.0, 0, 7L);
        TrialRecord record = TrialRecord.of(trial, TrialOutcome.failed("stopped"), 12.5);
        Path file = dir.resolve("out").resolve(ExperimentCommand.PARTIAL_TRIALS);
        try (PartialTrials sink = PartialTrials.open(file)) {
            sink.append(record);
            List<String> lines = Files.readAllLines(file);
            assertEquals(2, lines.size(), String.join("\n", lines));
            assertEquals(ResultsCsv.trialsHeader().strip(), lines.get(0));
            assertTrue(lines.get(1).startsWith("1x2x1,"), lines.get(1));
            assertTrue(lines.get(1).endsWith("stopped"), lines.get(1));
        }
    }
}
