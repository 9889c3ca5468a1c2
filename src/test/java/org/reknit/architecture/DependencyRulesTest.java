package org.reknit.architecture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The layering of docs/ARCHITECTURE.md, checked on the compiled main classes: no package refers to a package
 * above it or beside it, and neither packages nor top-level classes refer to each other in a cycle. A new
 * package must be given its layer here.
 */
class DependencyRulesTest {
    /**
     * Layers from the bottom; packages on one line are side by side and do not know each other. A package's
     * subpackages ({@code model.load}) are in its layer.
     */
    private static final List<List<String>> LAYERS = List.of(
            List.of("model", "trace"),
            List.of("script"),
            List.of("symbolic"),
            List.of("engine", "world"),
            List.of("pddl"),
            List.of("repair"),
            List.of("scenario"),
            List.of("api"),
            List.of("interaction", "experiment"),
            List.of("view", "assist"),
            List.of("cli"));

    private static ClassGraph graph;

    @BeforeAll
    static void read() {
        Path classes = Path.of("target", "classes", "org", "reknit");
        assertTrue(Files.isDirectory(classes), "compiled classes expected at " + classes.toAbsolutePath());
        graph = ClassGraph.of(Path.of("target", "classes"));
        assertTrue(graph.edges().size() > 100, "the scan found only " + graph.edges().size() + " classes");
        assertTrue(graph.edges().get("org/reknit/engine/Engine").contains("org/reknit/engine/Node"),
                "the scan must see Engine's use of Node");
    }

    @Test
    void everyPackageHasALayerAndRefersOnlyToLowerLayers() {
        List<String> problems = new ArrayList<>();
        graph.packageEdges().forEach((from, tos) -> {
            int level = layerOf(from);
            if (level < 0) {
                problems.add(from + " has no layer in DependencyRulesTest.LAYERS");
                return;
            }
            for (String to : tos) {
                int target = layerOf(to);
                if (target >= level && !layer(to).equals(layer(from))) {
                    problems.add(from + " (layer " + level + ") refers to " + to + " (layer " + target + ")"
                            + through(from, to));
                }
            }
        });
        assertEquals(List.of(), problems);
    }

    @Test
    void noPackageCycle() {
        assertEquals(List.of(), Cycles.of(graph.packageEdges()));
    }

    @Test
    void noClassCycle() {
        assertEquals(List.of(), Cycles.of(graph.edges()));
    }

    /**
     * Each name means one thing: no two top-level classes share a simple name, and no nested type takes the
     * name of a top-level class elsewhere ({@code JournalEntry.Candidate} beside {@code repair.Candidate}).
     * Nested types of different outer types may share one ({@code StepResult.Executed},
     * {@code EngineEvents.Executed}): they are always written with their outer type.
     */
    @Test
    void noTwinNames() {
        Map<String, List<String>> topLevel = new java.util.TreeMap<>();
        for (String c : graph.classes()) if (c.indexOf('$') < 0) topLevel.computeIfAbsent(simple(c), k -> new ArrayList<>()).add(c);
        List<String> problems = new ArrayList<>();
        topLevel.forEach((name, classes) -> {
            if (classes.size() > 1) problems.add(name + ": " + classes);
        });
        for (String c : graph.classes()) {
            String[] parts = simple(c).split("\\$");
            for (int i = 1; i < parts.length; i++) {
                if (parts[i].isEmpty() || Character.isDigit(parts[i].charAt(0))) break;
                List<String> twins = topLevel.get(parts[i]);
                if (twins != null) problems.add(c + " is named like " + twins);
            }
        }
        assertEquals(List.of(), problems);
    }

    @Test
    void theCycleFinderFindsACycle() {
        Map<String, Set<String>> g = Map.of("a", Set.of("b"), "b", Set.of("c"), "c", Set.of("a"), "d", Set.of("a"));
        assertEquals(List.of(Set.of("a", "b", "c")), Cycles.of(g));
    }

    /** The layer's name: the package's first part below org.reknit. */
    private static String layer(String pkg) {
        String rest = pkg.substring("org/reknit/".length());
        int slash = rest.indexOf('/');
        return slash < 0 ? rest : rest.substring(0, slash);
    }

    private static int layerOf(String pkg) {
        if (!pkg.startsWith("org/reknit/")) return -1;
        for (int i = 0; i < LAYERS.size(); i++) if (LAYERS.get(i).contains(layer(pkg))) return i;
        return -1;
    }

    /** Same-layer subpackages may know each other; the classes that make an offending edge, for the message. */
    private static String through(String from, String to) {
        List<String> pairs = new ArrayList<>();
        graph.edges().forEach((c, tos) -> {
            if (!ClassGraph.packageOf(c).equals(from)) return;
            for (String t : tos) if (ClassGraph.packageOf(t).equals(to)) pairs.add(simple(c) + " -> " + simple(t));
        });
        return ": " + String.join(", ", pairs);
    }

    private static String simple(String className) {
        return className.substring(className.lastIndexOf('/') + 1);
    }
}
