package org.reknit.experiment;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Random;

/**
 * Generates the synthetic hybrid models of the paper's evaluation: a tree of shape R x S x D over a
 * world of boolean facts, with each condition keeping its symbolic twin with probability {@code level},
 * plus a scenario with one disturbance. Deterministic: the same (shape, level, seed) gives the same
 * text. Stateless and thread-safe.
 */
public final class SyntheticModelGenerator {
    public static final int DEFAULT_MAX_REPAIRS = 10;

    private final int maxRepairs;

    public SyntheticModelGenerator() {
        this(DEFAULT_MAX_REPAIRS);
    }

    /** {@code maxRepairs} goes into the scenario's {@code repair} block. */
    public SyntheticModelGenerator(int maxRepairs) {
        this.maxRepairs = maxRepairs;
    }

    /** Trial {@code trialIndex} of an experiment with the given master seed. */
    public GeneratedTrial generate(Shape shape, double level, int trialIndex, long masterSeed) {
        return generate(shape, level, trialIndex, masterSeed, TrialSeeds.seed(masterSeed, shape, trialIndex));
    }

    /** A single model from an explicit seed (trial index 0). */
    public GeneratedTrial generate(Shape shape, double level, long seed) {
        return generate(shape, level, 0, seed, seed);
    }

    private GeneratedTrial generate(Shape shape, double level, int trialIndex, long masterSeed, long seed) {
        if (!(level >= 0 && level <= 1)) {
            throw new IllegalArgumentException("symbolic level must be in [0, 1], got " + level);
        }
        Random random = new Random(seed);
        SyntheticTree tree = new SyntheticTreeBuilder(shape, level, random).build();
        Disturbance disturbance = new DisturbancePicker(tree, random).pick();
        String about = String.format(Locale.ROOT, "urn:reknit:synthetic:%s:p%s:seed%d:trial%d",
                shape, levelText(level), masterSeed, trialIndex);
        String xml = new ModelXmlWriter(tree).write(about);
        String goal = tree.root.id;
        return new GeneratedTrial(shape, level, trialIndex, seed, goal, xml,
                ScenarioJson.write(goal, disturbance, maxRepairs), ScenarioJson.write(goal, null, maxRepairs),
                disturbance, tree.tasksInPreorder().size(), tree.primitivesInOrder.size(), operators(tree));
    }

    /** Writes {@code trial-N.xml} and {@code trial-N.scenario.json} into {@code dir} (created if needed). */
    public static Path writeTrial(Path dir, GeneratedTrial trial) throws IOException {
        Files.createDirectories(dir);
        Path model = dir.resolve(trial.name() + ".xml");
        Files.writeString(model, trial.modelXml(), StandardCharsets.UTF_8);
        Files.writeString(dir.resolve(trial.name() + ".scenario.json"), trial.scenarioJson(), StandardCharsets.UTF_8);
        return model;
    }

    public Path writeTrial(Path dir, Shape shape, double level, int trialIndex, long masterSeed) throws IOException {
        return writeTrial(dir, generate(shape, level, trialIndex, masterSeed));
    }

    static String levelText(double level) {
        String text = String.format(Locale.ROOT, "%.4f", level);
        text = text.replaceAll("0+$", "");
        return text.endsWith(".") ? text + "0" : text;
    }

    /** Primitives that the planner can use (spec section 4): a symbolic postcondition, and a symbolic
     * precondition unless there is no precondition at all. Abstract tasks here have neither. */
    private static int operators(SyntheticTree tree) {
        int n = 0;
        for (SyntheticTask p : tree.primitivesInOrder) {
            if (p.postconditionTwin && (!p.hasPrecondition() || p.preconditionTwin)) n++;
        }
        return n;
    }
}
