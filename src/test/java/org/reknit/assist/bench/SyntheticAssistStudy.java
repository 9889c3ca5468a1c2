package org.reknit.assist.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Function;
import java.util.stream.Collectors;

import org.reknit.api.RunOptions;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioParser;
import org.reknit.assist.AssistReport;
import org.reknit.assist.Assistant;
import org.reknit.assist.ConditionSite;
import org.reknit.assist.ModelTextWriter;
import org.reknit.assist.ObservationBudget;
import org.reknit.engine.EngineOptions;
import org.reknit.model.Condition;
import org.reknit.assist.TwinProposals;
import org.reknit.experiment.ExperimentBounds;
import org.reknit.experiment.GeneratedTrial;
import org.reknit.experiment.Shape;
import org.reknit.experiment.SyntheticModelGenerator;
import org.reknit.experiment.TrialOutcome;
import org.reknit.experiment.TrialRunner;
import org.reknit.experiment.TrialRunners;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.repair.Repairer;

/**
 * docs/ASSIST.md (a): the evaluation's synthetic models at p = 0 (no twin at all), given the twins the
 * assistant translates from their JavaScript without a human, against the same models at p = 1 (every twin
 * the generator writes). Same generator, seeds, scenarios and trial runner as docs/EVALUATION.md; trial i
 * at p = 0 and p = 1 is the same tree, world and disturbance (common random numbers), so the comparison
 * is paired. With {@code -Dassist.observe=true} the assistant also runs the model's undisturbed scenario (its
 * normal run, no human) and adds what the grounding scripts showed: effects and hidden requirements.
 * Usage: SyntheticAssistStudy OUT_DIR TRIALS SEED SHAPE...
 */
public final class SyntheticAssistStudy {
    private static final boolean OBSERVE = Boolean.getBoolean("assist.observe");
    /** No consistency check here (only twins are wanted), two runs of each script, few facts flipped. */
    private static final ObservationBudget BUDGET = new ObservationBudget(0, 16, 2);

    public static void main(String[] args) throws Exception {
        Path out = Path.of(args[0]);
        int trials = Integer.parseInt(args[1]);
        long seed = Long.parseLong(args[2]);
        Files.createDirectories(out);
        StringBuilder csv = new StringBuilder("shape,trial,kind,assistant_repaired,authored_repaired,assistant_candidates,authored_candidates,"
                + "assistant_goal,authored_goal,assistant_literals,authored_literals,common_literals,error\n");
        StringBuilder table = new StringBuilder("| shape | trials | breakdowns | repaired, assistant's twins | repaired, p = 1 twins | "
                + "both / only assistant / only p = 1 | goal achieved, assistant's / p = 1 | precision | recall | conditions identical | by kind pre / app / post (assistant vs p = 1) | s per trial |\n"
                + "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        SyntheticModelGenerator generator = new SyntheticModelGenerator();
        try (TrialRunner runner = TrialRunners.pipeline().get()) {
            for (int s = 3; s < args.length; s++) {
                Shape shape = Shape.parse(args[s]);
                long start = System.nanoTime();
                int broke = 0, repA = 0, rep1 = 0, both = 0, onlyA = 0, only1 = 0, errors = 0, goalA = 0, goal1 = 0;
                int[] kindN = new int[3], kindA = new int[3], kind1 = new int[3];
                TwinComparison total = new TwinComparison();
                for (int i = 0; i < trials; i++) {
                    GeneratedTrial none = generator.generate(shape, 0.0, i, seed);
                    GeneratedTrial all = generator.generate(shape, 1.0, i, seed);
                    String error = "";
                    TwinComparison cmp = new TwinComparison();
                    TrialOutcome a = null, h = null;
                    try {
                        GeneratedTrial assisted = withTwins(none, all, cmp);
                        a = runner.run(assisted, ExperimentBounds.DEFAULT);
                        h = runner.run(all, ExperimentBounds.DEFAULT);
                    } catch (RuntimeException e) {
                        error = e.toString().replace(',', ';');
                    }
                    total.addAll(cmp);
                    if (a == null || h == null || !a.ran() || !h.ran()) {
                        errors++;
                        if (error.isEmpty()) error = (a == null ? "" : String.valueOf(a.error())) + "/" + (h == null ? "" : String.valueOf(h.error()));
                    } else if (h.brokeDown()) {
                        broke++;
                        int k = h.breakdown().ordinal();
                        if (k >= 0 && k < 3) kindN[k]++;
                        if (a.repaired()) { repA++; if (k >= 0 && k < 3) kindA[k]++; }
                        if (h.repaired()) { rep1++; if (k >= 0 && k < 3) kind1[k]++; }
                        if (a.goalSucceeded()) goalA++;
                        if (h.goalSucceeded()) goal1++;
                        if (a.repaired() && h.repaired()) both++;
                        else if (a.repaired()) onlyA++;
                        else if (h.repaired()) only1++;
                    }
                    csv.append(shape).append(',').append(i).append(',').append(h == null ? "" : h.breakdown()).append(',')
                            .append(a != null && a.repaired()).append(',').append(h != null && h.repaired()).append(',')
                            .append(a == null ? "" : a.candidates()).append(',').append(h == null ? "" : h.candidates()).append(',')
                            .append(a != null && a.goalSucceeded()).append(',').append(h != null && h.goalSucceeded()).append(',')
                            .append(cmp.assistantLiterals).append(',').append(cmp.authorLiterals).append(',').append(cmp.common).append(',')
                            .append(error).append('\n');
                    if ((i + 1) % Math.max(1, trials / 10) == 0) System.err.printf("%s: %d/%d%n", shape, i + 1, trials);
                }
                double secs = (System.nanoTime() - start) / 1e9 / trials;
                table.append(String.format(Locale.ROOT, "| %s | %d | %d | %s | %s | %d / %d / %d | %s / %s | %.3f | %.3f | %d of %d | %s | %.2f |%n",
                        shape, trials, broke, pct(repA, broke), pct(rep1, broke), both, onlyA, only1, pct(goalA, broke), pct(goal1, broke), total.precision(), total.recall(),
                        total.identical, total.conditionsCompared,
                        kinds(kindN, kindA, kind1), secs));
                if (errors > 0) table.append("|  | errors: ").append(errors).append(" |||||||||\n");
                // Written after each shape: a long run that is stopped keeps the shapes it finished.
                Files.writeString(out.resolve("assist-trials.csv"), csv);
                Files.writeString(out.resolve("assist-summary.md"), table);
            }
        }
        System.out.print(table);
    }

    /** The p = 0 model with the assistant's twins written in; the comparison with the p = 1 twins is added to {@code cmp}. */
    static GeneratedTrial withTwins(GeneratedTrial none, GeneratedTrial all, TwinComparison cmp) {
        LoadResult bare = load(none);
        LoadResult authored = load(all);
        TwinProposals proposals = new TwinProposals(bare.modelSet(), Repairer.mergedWorld(bare.models()));
        Map<String, TwinProposals.Proposal> authorsByLabel = new TwinProposals(authored.modelSet(), Repairer.mergedWorld(authored.models()))
                .translations().stream().collect(Collectors.toMap(p -> p.site().label(), Function.identity()));
        List<ModelTextWriter.Insertion> insertions = new ArrayList<>();
        if (OBSERVE) {
            Scenario normal = ScenarioParser.parse(none.name() + ".undisturbed.scenario.json", none.undisturbedScenarioJson());
            RunOptions d = RunOptions.defaults();
            RunOptions options = new RunOptions(d.trustScripts(), java.time.Duration.ofSeconds(20), d.repairOverride(),
                    new EngineOptions(null, null, 50 * Math.max(1000, none.taskCount()), 10), false);
            AssistReport r = new Assistant(BUDGET).assist(bare, List.of(normal), options);
            for (AssistReport.ProposedTwin p : r.proposals()) {
                if (!p.proposed()) continue;
                insertions.add(new ModelTextWriter.Insertion(p.location(), Condition.Kind.valueOf(p.kind().toUpperCase()), p.strips()));
            }
        } else {
            for (TwinProposals.Proposal p : proposals.proposals()) {
                if (!p.translation().empty()) {
                    insertions.add(new ModelTextWriter.Insertion(p.site().condition().location(), p.site().kind(), p.translation().strips()));
                }
            }
        }
        String xml = ModelTextWriter.write(none.modelXml(), insertions);
        LoadResult written = new ModelLoader().loadString(none.name() + ".xml", xml);
        if (!written.ok()) throw new IllegalStateException(none.name() + ": the model with the assistant's twins does not load: " + written.errors().get(0));
        Map<String, org.reknit.model.Condition> writtenByLabel = new java.util.HashMap<>();
        for (ConditionSite s : ConditionSite.all(written.modelSet())) writtenByLabel.put(s.label(), s.condition());
        for (TwinProposals.Proposal author : authorsByLabel.values()) {
            if (author.site().condition().symbolic() == null) continue;
            org.reknit.model.Condition mine = writtenByLabel.get(author.site().label());
            cmp.add(author.site().label(), mine == null || mine.symbolic() == null ? List.of() : mine.symbolic().literals(),
                    author.site().condition().symbolic().literals());
        }
        return new GeneratedTrial(none.shape(), none.level(), none.trialIndex(), none.seed(), none.goalTaskId(), xml,
                none.scenarioJson(), none.undisturbedScenarioJson(), none.disturbance(), none.taskCount(), none.primitiveCount(),
                none.operatorCount());
    }

    private static LoadResult load(GeneratedTrial t) {
        LoadResult r = new ModelLoader().loadString(t.name() + ".xml", t.modelXml());
        if (!r.ok()) throw new IllegalStateException(t.name() + " does not load: " + r.errors().get(0));
        return r;
    }

    private static String pct(int n, int of) {
        return of == 0 ? "-" : String.format(Locale.ROOT, "%.1f %%", 100.0 * n / of);
    }

    private static String kinds(int[] n, int[] a, int[] h) {
        List<String> out = new ArrayList<>();
        for (int k = 0; k < 3; k++) out.add(n[k] == 0 ? "-" : pct(a[k], n[k]) + " vs " + pct(h[k], n[k]));
        return String.join(" / ", out);
    }

    private SyntheticAssistStudy() { }
}
