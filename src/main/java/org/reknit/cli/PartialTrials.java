package org.reknit.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.reknit.experiment.ResultsCsv;
import org.reknit.experiment.TrialRecord;

/**
 * Appends each trial's CSV row to a file as soon as the trial ends, so a long experiment that is stopped
 * (a time limit, a kill) still leaves the trials it ran.
 */
final class PartialTrials implements AutoCloseable {
    private final Writer writer;

    private PartialTrials(Writer writer) {
        this.writer = writer;
    }

    static PartialTrials open(Path file) throws IOException {
        Files.createDirectories(file.toAbsolutePath().getParent());
        Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8);
        w.write(ResultsCsv.trialsHeader());
        w.flush();
        return new PartialTrials(w);
    }

    synchronized void append(TrialRecord record) {
        try {
            writer.write(ResultsCsv.trialRow(record));
            writer.flush();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Override
    public void close() throws IOException {
        writer.close();
    }
}
