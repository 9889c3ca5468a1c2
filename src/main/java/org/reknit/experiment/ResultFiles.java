package org.reknit.experiment;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/** Writes an experiment's results into a directory: CSV, JSON, the Markdown table and both figures. */
public final class ResultFiles {
    public static final String TRIALS_CSV = "trials.csv";
    public static final String AGGREGATES_CSV = "aggregates.csv";
    public static final String RESULTS_JSON = "results.json";
    public static final String SUMMARY_MD = "summary.md";

    private ResultFiles() { }

    /** Returns the files written, in a fixed order. */
    public static List<Path> write(Path dir, ExperimentResults results) throws IOException {
        Files.createDirectories(dir);
        List<Path> written = List.of(
                write(dir.resolve(TRIALS_CSV), ResultsCsv.trials(results.records())),
                write(dir.resolve(AGGREGATES_CSV), ResultsCsv.aggregates(results.aggregates())),
                write(dir.resolve(RESULTS_JSON), ResultsJson.write(results)),
                write(dir.resolve(SUMMARY_MD), SummaryTable.markdown(results.aggregates())),
                write(dir.resolve(Figures.REPAIR_RATE_FILE), Figures.repairRate(results.aggregates())),
                write(dir.resolve(Figures.CANDIDATE_SOLVE_FILE), Figures.candidateSolveRate(results.aggregates())));
        return written;
    }

    private static Path write(Path file, String text) throws IOException {
        Files.writeString(file, text, StandardCharsets.UTF_8);
        return file;
    }
}
