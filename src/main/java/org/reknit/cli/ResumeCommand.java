package org.reknit.cli;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import org.reknit.api.RunOptions;
import org.reknit.api.RunReport;
import org.reknit.api.RunSetupException;
import org.reknit.api.Session;
import org.reknit.api.SessionSnapshot;
import org.reknit.model.load.LoadResult;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code reknit resume}: goes on from a snapshot that {@code reknit run --save-at} (or {@code Session.snapshot()})
 * wrote, on the models it names, and ends as the uninterrupted run would have: the same trace from there on,
 * the same report, the same exit code. No grounding script or scenario event that ran before the snapshot runs again.
 */
@Command(name = "resume", mixinStandardHelpOptions = true,
        description = "Goes on from a session snapshot (reknit run --save-at N FILE) and reports as the whole run would.")
public final class ResumeCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "FILE", description = "The snapshot.")
    Path snapshotFile;

    @Parameters(index = "1..*", paramLabel = "MODEL.xml", arity = "0..*",
            description = "The model files, in the order they were loaded (default: the files the snapshot names).")
    List<Path> models = new ArrayList<>();

    @Option(names = "--json", description = "Print the JSON report on stdout instead of the tree and trace.")
    boolean json;

    @Option(names = "--trust-scripts", description = "Let the model's scripts use Java (only you decide this, as for run).")
    boolean trustScripts;

    @Option(names = "--script-output", paramLabel = "FILE",
            description = "Write what the model's scripts print into FILE (default: standard error; never standard output).")
    Path scriptOutput;

    @Option(names = {"-v", "--verbose"}, description = "Also trace every condition evaluated and every decomposition.")
    boolean verbose;

    @Option(names = "--save-at", arity = "2", paramLabel = "N FILE",
            description = "Stop after N more engine steps and write the snapshot to FILE again (exit 0).")
    List<String> saveAt;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        SaveAt save;
        try {
            save = SaveAt.of(saveAt);
        } catch (IllegalArgumentException e) {
            err.println("reknit resume: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
        SessionSnapshot snapshot;
        try {
            snapshot = SessionSnapshot.read(snapshotFile);
        } catch (RunSetupException e) {
            err.println("reknit resume: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
        List<Path> files = models.isEmpty() ? snapshot.models().stream().map(m -> Path.of(m.file())).toList() : models;
        for (Path f : files) {
            if (!Files.exists(f)) {
                err.println("reknit resume: " + f + ": no such file" + (models.isEmpty()
                        ? " (the snapshot names it; give the model files after the snapshot if they moved)" : ""));
                return ExitCodes.BAD_INPUT;
            }
        }
        LoadResult loaded = CheckedModels.loadOrReport(files, err);
        if (loaded == null) return ExitCodes.BAD_INPUT;
        RunOptions options = optionsOf(snapshot, trustScripts);
        try (ScriptOutputRedirect scripts = ScriptOutputRedirect.to(scriptOutput);
             Session session = Session.restore(loaded, snapshot, options)) {
            if (!json) session.subscribe(new TextTrace(out, verbose, session::tree));
            RunReport report = save == null ? session.run() : save.run(session, err);
            if (report == null) {
                save.saved(session, json, out);
                return ExitCodes.OK;
            }
            return ReportOutput.print(report, session, json, out);
        } catch (RunSetupException e) {
            err.println("reknit resume: " + snapshotFile + ": " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        } catch (java.io.IOException e) {
            err.println("reknit resume: cannot write the scripts' output to " + scriptOutput + ": " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
    }

    /** The budget of the run that was saved, what it spent of it, and its bound of one script call go on (docs/SESSIONS.md). */
    static RunOptions optionsOf(SessionSnapshot snapshot, boolean trust) {
        RunOptions options = RunOptions.defaults().withTrust(trust).withBudget(snapshot.budget().limits());
        Long perCall = snapshot.budget().scriptCallMillis();
        return perCall == null ? options : options.withScriptTimeout(java.time.Duration.ofMillis(perCall));
    }
}
