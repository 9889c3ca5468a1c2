package org.reknit.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;


import org.reknit.scenario.RepairSettings;
import org.reknit.api.RunOptions;
import org.reknit.api.RunReport;
import org.reknit.api.RunSetupException;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioChecker;
import org.reknit.scenario.ScenarioException;
import org.reknit.scenario.ScenarioParser;
import org.reknit.api.Session;
import org.reknit.view.SessionPictures;
import org.reknit.view.TreePictures;
import org.reknit.assist.BreakdownJournal;
import org.reknit.repair.Repairer;
import org.reknit.model.ModelSet;
import org.reknit.model.SourceLocation;
import org.reknit.model.TaskClass;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.script.RunBudget;
import org.reknit.script.ScriptRuntime;
import org.reknit.symbolic.Planner;
import org.reknit.symbolic.PrologStripsPlanner;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import org.reknit.api.ModelValidation;

/** {@code reknit run}: executes a goal, repairing breakdowns, and prints the tree and trace or a JSON report. */
@Command(name = "run", mixinStandardHelpOptions = true,
        description = "Executes the goal of a scenario on task models, repairing breakdowns with the symbolic planner.")
public final class RunCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(paramLabel = "MODEL.xml", arity = "1..*",
            description = "Model files, loaded in this order (a model's references must come before it).")
    List<Path> models;

    @Option(names = "--scenario", paramLabel = "FILE.json", description = "Goal, inputs, world events and repair settings.")
    Path scenarioFile;

    @Option(names = "--goal", paramLabel = "TASK", description = "The goal task, when there is no scenario (or to override its goal).")
    String goal;

    @Option(names = "--input", paramLabel = "NAME=JS",
            description = "An input slot of the goal and a JavaScript expression for it; repeatable, and it overrides the scenario's input of that name.")
    Map<String, String> inputs = new LinkedHashMap<>();

    @Option(names = "--script-output", paramLabel = "FILE",
            description = "Write what the model's scripts print into FILE (default: standard error; never standard output).")
    Path scriptOutput;

    @Option(names = "--json", description = "Print the JSON report on stdout instead of the tree and trace.")
    boolean json;

    @Option(names = "--trust-scripts", description = "Let the model's scripts use Java (as Disco models may). Off by default: scripts are sandboxed.")
    boolean trustScripts;

    @Option(names = "--no-repair", description = "Do not repair breakdowns: a breakdown ends the run unrepaired.")
    boolean noRepair;

    @Mixin
    RepairBoundsOptions bounds = new RepairBoundsOptions();

    @Option(names = "--max-nesting", paramLabel = "N", description = "How deep a repair of a repair step may go (default 3).")
    Integer maxNesting;

    @Option(names = "--script-timeout-ms", paramLabel = "MS", description = "Time budget of one script call (default 2000).")
    Long scriptTimeout;

    @Option(names = "--max-run-ms", paramLabel = "MS",
            description = "Wall-time budget of the whole run's steps, through --save-at and resume (default 300000; 0: none).")
    Long maxRunMillis;

    @Option(names = "--max-script-total-ms", paramLabel = "MS",
            description = "Budget of all script calls of the run together (default 60000; 0: none).")
    Long maxScriptTotalMillis;

    @Option(names = "--export-pddl", paramLabel = "DIR",
            description = "Write each problem put to the planner as PDDL (call-NNN.domain.pddl, call-NNN.problem.pddl) into DIR.")
    Path exportPddl;

    @Option(names = "--journal", paramLabel = "FILE",
            description = "Append each breakdown (kind, task, condition, state, candidates, outcome) to FILE, one JSON line each, for reknit assist --history.")
    Path journal;

    @Option(names = {"-v", "--verbose"}, description = "Also trace every condition evaluated and every decomposition.")
    boolean verbose;

    @Option(names = "--save-at", arity = "2", paramLabel = "N FILE",
            description = "Stop after N engine steps and write the session's snapshot to FILE (exit 0; reknit resume FILE "
                    + "goes on). A run that ends before step N reports as usual and writes nothing.")
    List<String> saveAt;

    @Option(names = "--tree", paramLabel = "FILE",
            description = "Also draw the final tree (FILE.svg, or FILE.dot for Graphviz), or the whole run as one offline "
                    + "page (FILE.html: the timeline, and each breakdown with its trees, state, candidates, planner calls).")
    Path treeFile;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        // tuProlog's first engine takes a few hundred ms to start: start it on the other core while models load.
        CompletableFuture<Planner> warmPlanner = CompletableFuture.supplyAsync(() -> {
            PrologStripsPlanner p = new PrologStripsPlanner();
            p.warmUp();
            return p;
        });
        // Both while the checker's GraalJS starts (ScriptCheckerInAdvance).
        LoadResult parsed = new ModelLoader().load(models);
        ReadScenario read = ReadScenario.of(this::scenario);
        try (ScriptRuntime checker = ScriptCheckerInAdvance.take()) {
            return call(out, err, warmPlanner, ModelValidation.checkScripts(parsed, models, checker), read, checker);
        }
    }

    /** The scenario, read before the models are checked; a problem with it is said only after theirs. */
    private record ReadScenario(Scenario scenario, RuntimeException problem) {
        static ReadScenario of(java.util.function.Supplier<Scenario> read) {
            try {
                return new ReadScenario(read.get(), null);
            } catch (RuntimeException e) {
                return new ReadScenario(null, e);
            }
        }

        Scenario get() {
            if (problem != null) throw problem;
            return scenario;
        }
    }

    private int call(PrintWriter out, PrintWriter err, CompletableFuture<Planner> warmPlanner, LoadResult loaded,
            ReadScenario read, ScriptRuntime checker) {
        if (!loaded.ok()) {
            DiagnosticPrinter.printText(loaded.diagnostics(), err);
            return ExitCodes.BAD_INPUT;
        }
        Scenario scenario;
        try {
            scenario = read.get();
        } catch (ScenarioException e) {
            err.println(e.location().line() == 0 ? "reknit: " + e.getMessage() : e.getMessage());
            return ExitCodes.BAD_INPUT;
        } catch (IllegalArgumentException e) {
            err.println("reknit run: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
        if (scenario == null) {
            err.println("reknit run: say which task to run: --goal TASK, or a --scenario file with a \"goal\"");
            return ExitCodes.BAD_INPUT;
        }
        if (treeFile != null && TreePictures.formatOf(treeFile) == null) {
            err.println("reknit run: --tree " + treeFile + ": " + TreePictures.NAMES);
            return ExitCodes.BAD_INPUT;
        }
        List<String> problems = checkScenario(scenario, loaded, checker);
        if (!problems.isEmpty()) {
            problems.forEach(err::println);
            return ExitCodes.BAD_INPUT;
        }
        RunOptions options;
        SaveAt save;
        try {
            save = SaveAt.of(saveAt);
            options = options(scenario).withSnapshots(save != null);
        } catch (IllegalArgumentException e) {
            err.println("reknit run: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
        Planner planner = warmPlanner.join();
        if (exportPddl != null) {
            try {
                planner = new PddlExportingPlanner(planner, exportPddl, err);
            } catch (java.io.IOException e) {
                err.println("reknit run: cannot write PDDL into " + exportPddl + ": " + e.getMessage());
                return ExitCodes.BAD_INPUT;
            }
        }
        String trustWarning = Session.trustWarning(scenario, options);
        if (trustWarning != null) err.println("warning: " + trustWarning);
        try (ScriptOutputRedirect scripts = ScriptOutputRedirect.to(scriptOutput);
             Session session = Session.open(loaded, scenario, options, planner)) {
            if (!json) session.subscribe(new TextTrace(out, verbose, session::tree));
            SessionPictures pictures = treeFile == null ? null : SessionPictures.watch(session);
            RunReport report;
            try (BreakdownJournal j = journal == null ? null : new BreakdownJournal(session,
                    Repairer.mergedWorld(loaded.models()), models.get(models.size() - 1).toString(), scenario.fileName(), journal)) {
                if (j != null) session.subscribe(j);
                report = save == null ? session.run() : save.run(session, err);
            } catch (java.io.IOException e) {
                err.println("reknit run: cannot write the journal " + journal + ": " + e.getMessage());
                return ExitCodes.BAD_INPUT;
            }
            if (report == null) {
                save.saved(session, json, out);
                return ExitCodes.OK;
            }
            if (treeFile != null) {
                try {
                    pictures.write(treeFile, report);
                } catch (java.io.IOException e) {
                    err.println("reknit run: cannot write the picture " + treeFile + ": " + e.getMessage());
                    return ExitCodes.BAD_INPUT;
                }
            }
            return ReportOutput.print(report, session, json, out);
        } catch (RunSetupException e) {
            err.println(e.getMessage());
            return ExitCodes.BAD_INPUT;
        } catch (java.io.IOException e) {
            err.println("reknit run: cannot write the scripts' output to " + scriptOutput + ": " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
    }

    /** The scenario file's, with the goal and inputs given on the command line in place of its own. */
    private Scenario scenario() {
        Scenario file = scenarioFile == null ? null : ScenarioParser.parse(scenarioFile);
        if (file == null && goal == null) return null;
        Scenario s = file != null ? file : Scenario.forGoal(goal);
        String goalId = goal != null ? goal : s.goal();
        SourceLocation goalAt = goal != null ? commandLine("--goal") : s.goalLocation();
        Map<String, String> in = new LinkedHashMap<>(s.inputs());
        Map<String, SourceLocation> inAt = new LinkedHashMap<>(s.inputLocations());
        inputs.forEach((name, js) -> {
            in.put(name, js);
            inAt.put(name, commandLine("--input " + name));
        });
        return new Scenario(s.fileName(), goalId, goalAt, in, inAt, s.events(), s.repair(), s.trustScripts(),
                s.turns());
    }

    /** Problems with what was typed are said as this command's, not at a line of a file. */
    private static SourceLocation commandLine(String option) {
        return new SourceLocation("reknit run: " + option, 0, 0);
    }

    private static List<String> checkScenario(Scenario scenario, LoadResult loaded, ScriptRuntime runtime) {
        ModelSet models = loaded.modelSet();
        List<String> ids = new java.util.ArrayList<>();
        for (TaskClass t : models.tasks()) ids.add(t.id());
        java.util.function.Function<String, java.util.Collection<String>> inputsOf = name -> {
            TaskClass t = models.findByName(name);
            return t == null ? null : t.inputs().stream().map(org.reknit.model.Slot::name).toList();
        };
        return ScenarioChecker.check(scenario, name -> models.findByName(name) != null, ids, inputsOf, runtime);
    }

    private RunOptions options(Scenario scenario) {
        RepairSettings merged = bounds.over(scenario.repair(), scenario.repair().enabled() && !noRepair, maxNesting);
        RunOptions o = RunOptions.defaults().withTrust(trustScripts).withRepair(merged);
        if (scriptTimeout != null) {
            if (scriptTimeout < 1) throw new IllegalArgumentException("--script-timeout-ms must be at least 1");
            o = o.withScriptTimeout(Duration.ofMillis(scriptTimeout));
        }
        if (maxRunMillis != null && maxRunMillis < 0) throw new IllegalArgumentException("--max-run-ms must be 0 or more");
        if (maxScriptTotalMillis != null && maxScriptTotalMillis < 0) {
            throw new IllegalArgumentException("--max-script-total-ms must be 0 or more");
        }
        RunBudget budget = o.budget();
        return o.withBudget(new RunBudget(maxRunMillis == null ? budget.wall() : Duration.ofMillis(maxRunMillis),
                maxScriptTotalMillis == null ? budget.scripts() : Duration.ofMillis(maxScriptTotalMillis)));
    }
}
