package org.reknit.api.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;

import org.reknit.api.RunOptions;
import org.reknit.api.Session;
import org.reknit.api.SessionSnapshot;
import org.reknit.experiment.GeneratedTrial;
import org.reknit.experiment.Shape;
import org.reknit.experiment.SyntheticModelGenerator;
import org.reknit.model.SourceLocation;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioParser;

/**
 * Figures for docs/SESSIONS.md (run by scripts/bench-snapshot): for a model, a session paused half-way through its
 * run; the size of its snapshot (characters of JSON), the time to write it ({@code snapshot().toJson()}) and the time
 * to restore it ({@code SessionSnapshot.parse} and {@code Session.restore}: a new runtime, the init scripts, the world
 * and the tree). Each round times {@code N} snapshots and {@code N} restores after a warm-up; the medians of each
 * round are printed, then the median over the rounds. Usage: {@code SnapshotBench MODEL ROUNDS N}, MODEL one of
 * {@code door} (door.xml, door-nested), {@code generated} (an experiment trial of shape 3x3x4, seed 7, level 0.5),
 * {@code corpus} (Disco's Team.xml, _Strategy1; skipped without ../shared/corpus). The machine is shared: compare
 * medians and ratios, with the load.
 */
public final class SnapshotBench {
    private record Case(String name, Supplier<LoadResult> models, Scenario scenario) { }

    public static void main(String[] args) {
        String which = args.length > 0 ? args[0] : "door";
        int rounds = args.length > 1 ? Integer.parseInt(args[1]) : 3;
        int n = args.length > 2 ? Integer.parseInt(args[2]) : 20;
        Case c = switch (which) {
            case "door" -> new Case("door (door-nested)", () -> new ModelLoader().load(Path.of("models/door.xml")),
                    ScenarioParser.parse(Path.of("models/door-nested.scenario.json")));
            case "generated" -> {
                GeneratedTrial t = new SyntheticModelGenerator().generate(Shape.parse("3x3x4"), 0.5, 0, 7);
                yield new Case("generated " + t.name() + " (3x3x4)", () -> new ModelLoader().loadString(t.name() + ".xml", t.modelXml()),
                        ScenarioParser.parse(t.name() + ".scenario.json", t.scenarioJson()));
            }
            case "corpus" -> {
                Path disco = Path.of("../shared/corpus/disco-models/disco");
                if (!Files.isDirectory(disco)) {
                    System.out.println("corpus: skipped, ../shared/corpus is not beside the repository");
                    yield null;
                }
                yield new Case("corpus Team.xml _Strategy1", () -> new ModelLoader().load(
                        List.of(disco.resolve("Disco.xml"), disco.resolve("Team.xml"))),
                        new Scenario("<bench>", "_Strategy1", new SourceLocation("<bench>", 0, 0), java.util.Map.of(),
                                java.util.Map.of(), List.of(), null, null));
            }
            default -> throw new IllegalArgumentException("MODEL: door | generated | corpus");
        };
        if (c != null) new SnapshotBench().measure(c, rounds, n);
    }

    private void measure(Case c, int rounds, int n) {
        RunOptions options = RunOptions.defaults().withSnapshots(true);
        LoadResult models = c.models().get();
        long steps;
        try (Session whole = Session.open(models, c.scenario(), options)) {
            whole.run();
            steps = whole.stepsTaken();
        }
        int at = (int) Math.max(1, steps / 2);
        String json;
        try (Session s = Session.open(models, c.scenario(), options)) {
            s.runSteps(at);
            json = s.snapshot().toJson();
        }
        List<Double> writes = new ArrayList<>(), restores = new ArrayList<>();
        for (int round = 0; round <= rounds; round++) {
            List<Double> w = new ArrayList<>(), r = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                try (Session s = Session.open(models, c.scenario(), options)) {
                    s.runSteps(at);
                    long t0 = System.nanoTime();
                    String text = s.snapshot().toJson();
                    w.add((System.nanoTime() - t0) / 1e6);
                    // Only the budget's figures (times spent) differ from one snapshot to the next.
                    if (Math.abs(text.length() - json.length()) > 20) throw new IllegalStateException("the snapshot changed size");
                }
                long t0 = System.nanoTime();
                try (Session s = Session.restore(models, SessionSnapshot.parse("bench", json), options)) {
                    r.add((System.nanoTime() - t0) / 1e6);
                }
            }
            if (round == 0) continue; // the warm-up round
            writes.add(median(w));
            restores.add(median(r));
            System.out.printf(Locale.ROOT, "%s round %d: write %.1f ms, restore %.1f ms (medians of %d)%n", c.name(), round,
                    median(w), median(r), n);
        }
        System.out.printf(Locale.ROOT, "%s: %d steps, snapshot at step %d: %,d characters of JSON; write median %.1f ms, "
                        + "restore median %.1f ms (medians of %d rounds of %d)%n", c.name(), steps, at, json.length(),
                median(writes), median(restores), rounds, n);
    }

    private static double median(List<Double> xs) {
        List<Double> sorted = new ArrayList<>(xs);
        Collections.sort(sorted);
        int m = sorted.size() / 2;
        return sorted.size() % 2 == 1 ? sorted.get(m) : (sorted.get(m - 1) + sorted.get(m)) / 2;
    }
}
