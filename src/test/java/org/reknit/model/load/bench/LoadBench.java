package org.reknit.model.load.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.reknit.experiment.Shape;
import org.reknit.experiment.SyntheticModelGenerator;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;

/**
 * The median cost of {@link ModelLoader#loadString} on the synthetic models the evaluation generates, in one
 * warm JVM. The machine is shared, so the figures are medians over many loads, of wall time and of the loading
 * thread's CPU time (which a busy neighbour disturbs less).
 * With {@code -Dbench.baseline=DIR} (a {@code target/classes} of another build) the loader of DIR is timed too,
 * alternating load by load with this one in the same JVM, so that both see the same machine; the ratio is
 * this build's median over the baseline's.
 * Usage: LoadBench [LOADS] [SHAPES...]   (defaults 30, shapes 1x5x4 3x3x3 2x5x6; 2x5x6 gets a fifth of LOADS)
 */
public final class LoadBench {
    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();

    private LoadBench() { }

    public static void main(String[] args) throws Exception {
        int loads = args.length > 0 ? Integer.parseInt(args[0]) : 30;
        List<String> shapes = args.length > 1 ? Arrays.asList(args).subList(1, args.length) : List.of("1x5x4", "3x3x3", "2x5x6");
        String baselineDir = System.getProperty("bench.baseline");
        List<Loader> loaders = new ArrayList<>(List.of(new Current()));
        if (baselineDir != null) loaders.add(new Baseline(Path.of(baselineDir)));
        System.out.printf("%-7s %-9s %8s %10s %6s %10s %10s %10s%n", "shape", "loader", "tasks", "bytes", "loads",
                "wall ms", "cpu ms", "min ms");
        for (String shape : shapes) {
            String xml = new SyntheticModelGenerator().generate(Shape.parse(shape), 0.5, 0, 1L).modelXml();
            String name = shape + ".xml";
            // the big model takes seconds a load while cold; fewer loads of it give as steady a median
            int n = shape.equals("2x5x6") ? Math.max(5, loads / 5) : loads;
            for (Loader l : loaders) for (int i = 0; i < Math.max(3, n / 2); i++) l.load(name, xml);
            long[][] wall = new long[loaders.size()][n];
            long[][] cpu = new long[loaders.size()][n];
            for (int i = 0; i < n; i++) {
                for (int k = 0; k < loaders.size(); k++) {
                    long c0 = THREADS.getCurrentThreadCpuTime();
                    long t0 = System.nanoTime();
                    loaders.get(k).load(name, xml);
                    wall[k][i] = System.nanoTime() - t0;
                    cpu[k][i] = THREADS.getCurrentThreadCpuTime() - c0;
                }
            }
            int tasks = new ModelLoader().loadString(name, xml).models().stream().mapToInt(m -> m.tasks().size()).sum();
            for (int k = 0; k < loaders.size(); k++) {
                Arrays.sort(wall[k]);
                Arrays.sort(cpu[k]);
                System.out.printf("%-7s %-9s %8d %10d %6d %10.2f %10.2f %10.2f%n", shape, loaders.get(k).label(), tasks,
                        xml.getBytes(StandardCharsets.UTF_8).length, n, wall[k][n / 2] / 1e6, cpu[k][n / 2] / 1e6, wall[k][0] / 1e6);
            }
            if (loaders.size() == 2) {
                System.out.printf("%-7s %-9s this/baseline: wall %.2f, cpu %.2f%n", shape, "ratio",
                        wall[0][n / 2] / (double) wall[1][n / 2], cpu[0][n / 2] / (double) cpu[1][n / 2]);
            }
        }
    }

    private interface Loader {
        String label();

        void load(String name, String xml) throws Exception;
    }

    private static final class Current implements Loader {
        @Override
        public String label() {
            return "this";
        }

        @Override
        public void load(String name, String xml) {
            LoadResult r = new ModelLoader().loadString(name, xml);
            if (!r.ok()) throw new IllegalStateException(r.diagnostics().toString());
        }
    }

    private static final class Baseline implements Loader {
        private final BaselineLoader loader;

        Baseline(Path classes) throws Exception {
            loader = new BaselineLoader(classes);
        }

        @Override
        public String label() {
            return "baseline";
        }

        @Override
        public void load(String name, String xml) throws Exception {
            if (!loader.loadsWithoutErrors(name, xml)) throw new IllegalStateException("the baseline loader reports errors");
        }
    }
}
