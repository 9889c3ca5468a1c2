package org.reknit.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

import org.reknit.api.RunOptions;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioException;
import org.reknit.scenario.ScenarioParser;
import org.reknit.assist.AssistReport;
import org.reknit.assist.AssistText;
import org.reknit.assist.Assistant;
import org.reknit.assist.BreakdownJournal;
import org.reknit.assist.JournalEntry;
import org.reknit.assist.ModelWriting;
import org.reknit.assist.ScenarioFiles;
import org.reknit.model.load.LoadResult;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code reknit assist}: the modelling assistant (coverage, twins, consistency, effects, breakdown history). */
@Command(name = "assist", mixinStandardHelpOptions = true,
        description = "Says which conditions and tasks the planner can use and why not, proposes symbolic twins from the "
                + "model's JavaScript and grounding scripts, checks every twin against its JavaScript on real and perturbed "
                + "states, and ranks what would have repaired the breakdowns of a journal.")
public final class AssistCommand implements Callable<Integer> {
    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    @Spec
    CommandSpec spec;

    @Parameters(paramLabel = "MODEL.xml", arity = "1..*", description = "Model files, loaded in this order.")
    List<Path> models;

    @Option(names = "--scenario", paramLabel = "FILE.json",
            description = "A scenario to run for the checks (repeatable). Default: each model's MODEL*.scenario.json beside it.")
    List<Path> scenarios = new ArrayList<>();

    @Option(names = "--write", paramLabel = "OUT",
            description = "Write the model with the proposed twins added (a file for one model, a directory for several).")
    Path write;

    @Option(names = "--history", paramLabel = "FILE",
            description = "A breakdown journal (reknit run --journal FILE): rank what one more twin or operator would have repaired.")
    Path history;

    @Option(names = "--json", description = "Print the report as JSON.")
    boolean json;

    @Option(names = "--trust-scripts", description = "Let the model's scripts use Java (as in reknit run).")
    boolean trustScripts;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        LoadResult loaded = CheckedModels.loadOrReport(models, err);
        if (loaded == null) return ExitCodes.BAD_INPUT;
        List<Scenario> runs = new ArrayList<>();
        try {
            for (Path p : scenarios.isEmpty() ? besideModels() : scenarios) runs.add(ScenarioParser.parse(p));
        } catch (ScenarioException e) {
            err.println(e.getMessage());
            return ExitCodes.BAD_INPUT;
        } catch (IOException e) {
            err.println("reknit assist: cannot list the scenarios beside the models: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
        List<JournalEntry> journal = List.of();
        if (history != null) {
            try {
                journal = BreakdownJournal.read(history);
            } catch (IOException e) {
                err.println("reknit assist: cannot read the journal " + history + ": " + e.getMessage());
                return ExitCodes.BAD_INPUT;
            } catch (IllegalArgumentException e) {
                err.println(e.getMessage());
                return ExitCodes.BAD_INPUT;
            }
        }
        AssistReport report = new Assistant().assist(loaded, runs, RunOptions.defaults().withTrust(trustScripts), journal);
        if (write != null) {
            try {
                List<Path> written = ModelWriting.write(loaded, models, report, write);
                if (!json) written.forEach(p -> out.println("wrote " + p));
            } catch (IOException | IllegalArgumentException e) {
                err.println("reknit assist: " + e.getMessage());
                return ExitCodes.BAD_INPUT;
            }
        }
        if (json) {
            try {
                out.println(JSON.writeValueAsString(report));
            } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
                throw new IllegalStateException("the report could not be written as JSON", e);
            }
        } else {
            AssistText.print(report, out);
        }
        return ExitCodes.OK;
    }

    private List<Path> besideModels() throws IOException {
        List<Path> found = new ArrayList<>();
        for (Path m : models) found.addAll(ScenarioFiles.beside(m));
        return found;
    }

}
