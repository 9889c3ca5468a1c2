package org.reknit.script.bench;

import java.io.File;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.net.MalformedURLException;
import java.net.URL;
import java.net.URLClassLoader;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Two builds of Reknit timed in one JVM, each in a class loader of its own, round by round (A B B A, then
 * B A A B): on a loaded machine, whatever the load does to one side it does to the other within the same
 * fraction of a second, which separate JVMs cannot give. The time is the calling thread's CPU time.
 * Prints, per variant of {@link PerCallVariants}, the medians of A and B and the median of the rounds' B/A.
 * Usage: PairedBench ROUNDS CALLS CLASSPATH_A CLASSPATH_B [VARIANT...]; scripts/bench-percall runs it.
 */
public final class PairedBench {
    private static final int WARM_UP_ROUNDS = 10;

    private PairedBench() {
    }

    public static void main(String[] args) throws Exception {
        int rounds = Integer.parseInt(args[0]);
        int calls = Integer.parseInt(args[1]);
        List<Map<String, Runnable>> sides = List.of(variants(args[2], calls), variants(args[3], calls));
        List<String> names = args.length > 4 ? Arrays.asList(args).subList(4, args.length)
                : new ArrayList<>(sides.get(0).keySet());
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        Map<String, List<double[]>> times = new LinkedHashMap<>();
        names.forEach(n -> times.put(n, new ArrayList<>()));
        for (int r = 0; r < WARM_UP_ROUNDS + rounds; r++) {
            int[] order = r % 2 == 0 ? new int[]{0, 1, 1, 0} : new int[]{1, 0, 0, 1};
            for (String name : names) {
                double[] nanosPerCall = new double[2];
                for (int side : order) {
                    long start = threads.getCurrentThreadCpuTime();
                    sides.get(side).get(name).run();
                    nanosPerCall[side] += (threads.getCurrentThreadCpuTime() - start) / (2.0 * calls);
                }
                if (r >= WARM_UP_ROUNDS) times.get(name).add(nanosPerCall);
            }
        }
        System.out.printf("%-16s %9s %9s %8s%n", "variant", "A ns", "B ns", "B/A");
        for (String name : names) {
            List<double[]> t = times.get(name);
            System.out.printf("%-16s %9.1f %9.1f %8.3f%n", name, median(t, x -> x[0]), median(t, x -> x[1]),
                    median(t, x -> x[1] / x[0]));
        }
        System.exit(0); // the variants' runtimes stay open to the end: do not wait for their threads
    }

    @SuppressWarnings("unchecked")
    private static Map<String, Runnable> variants(String classPath, int calls) throws Exception {
        List<URL> urls = new ArrayList<>();
        for (String entry : classPath.split(File.pathSeparator)) urls.add(url(entry));
        ClassLoader loader = new URLClassLoader(urls.toArray(new URL[0]), ClassLoader.getPlatformClassLoader());
        Thread.currentThread().setContextClassLoader(loader);
        return (Map<String, Runnable>) loader.loadClass(PerCallVariants.class.getName())
                .getMethod("variants", int.class).invoke(null, calls);
    }

    private static URL url(String path) throws MalformedURLException {
        return new File(path).toURI().toURL();
    }

    private static double median(List<double[]> rounds, java.util.function.ToDoubleFunction<double[]> f) {
        double[] v = rounds.stream().mapToDouble(f).sorted().toArray();
        return v.length % 2 == 1 ? v[v.length / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
    }
}
