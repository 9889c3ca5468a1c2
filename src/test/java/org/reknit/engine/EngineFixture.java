package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Assumptions;
import org.reknit.model.TaskClass;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.ScriptPolicy;
import org.reknit.trace.EventStream;

/** Loads a model, makes an engine on a sandboxed runtime, and runs it until it stops doing things. */
final class EngineFixture implements AutoCloseable {
    final LoadResult loaded;
    final GraalScriptRuntime runtime;
    final EventStream events = new EventStream();
    final EventStream.Recorder recorder = new EventStream.Recorder();
    final Engine engine;

    private EngineFixture(LoadResult loaded, ScriptPolicy policy) {
        this(loaded, policy, EngineOptions.defaults());
    }

    private EngineFixture(LoadResult loaded, ScriptPolicy policy, EngineOptions options) {
        this.loaded = loaded;
        assertTrue(loaded.ok(), () -> "model does not load: " + loaded.diagnostics());
        this.runtime = new GraalScriptRuntime(policy);
        events.subscribe(recorder);
        this.engine = new Engine(loaded.modelSet(), runtime, events, options);
        engine.runInitScripts();
    }

    /** A model of ../shared/corpus/fidelity-cases (README there), read in place; skipped when absent. */
    static EngineFixture fidelityCase(ScriptPolicy policy, EngineOptions options, String file) {
        Path root = Path.of("../shared/corpus/fidelity-cases");
        Assumptions.assumeTrue(Files.isDirectory(root), "the shared corpus " + root.toAbsolutePath() + " is absent");
        return new EngineFixture(new ModelLoader().load(List.of(root.resolve(file))), policy, options);
    }

    static EngineFixture ofXml(String xml) {
        return new EngineFixture(new ModelLoader().loadString("test.xml", xml), ScriptPolicy.sandboxed());
    }

    static EngineFixture ofXml(String name, String xml, ScriptPolicy policy, EngineOptions options) {
        return new EngineFixture(new ModelLoader().loadString(name, xml), policy, options);
    }

    static EngineFixture ofXml(String name, String xml, ScriptPolicy policy) {
        return new EngineFixture(new ModelLoader().loadString(name, xml), policy);
    }

    /** Corpus models, read in place; the test is skipped (not failed) when the shared corpus is absent. */
    static EngineFixture corpus(ScriptPolicy policy, String... relative) {
        return ofFiles(policy, corpusFiles(relative));
    }

    static Path[] corpusFiles(String... relative) {
        Path root = Path.of("../shared/corpus/disco-models");
        Assumptions.assumeTrue(Files.isDirectory(root), "the shared corpus " + root.toAbsolutePath() + " is absent");
        Path[] files = new Path[relative.length];
        for (int i = 0; i < relative.length; i++) files[i] = root.resolve(relative[i]);
        return files;
    }

    /** The node at a path such as {@code A/b} (step names below the goal), or fails. */
    Node node(String path) {
        Node found = find(engine.goal(), path);
        if (found == null) throw new AssertionError("no node " + path + " in\n" + TreePrinter.print(engine.goal()));
        return found;
    }

    private static Node find(Node n, String path) {
        if (n.path().equals(path)) return n;
        for (Node c : n.children()) {
            Node f = find(c, path);
            if (f != null) return f;
        }
        return null;
    }

    /** A slot of a node as a Java value (String/Double/Boolean), or null when undefined or an object. */
    /** Each path has its status (the tree printed when one does not). */
    void assertStatuses(Map<String, NodeStatus> expected) {
        expected.forEach((path, status) -> org.junit.jupiter.api.Assertions.assertEquals(status, node(path).status(),
                path + "\n" + tree()));
    }

    Object slot(String path, String slot) {
        return runtime.toJava(runtime.get(node(path).self(), slot));
    }

    boolean undefined(String path, String slot) {
        return runtime.isUndefined(runtime.get(node(path).self(), slot));
    }

    /** The events of one type recorded so far. */
    <T> List<T> events(Class<T> type) {
        List<T> out = new ArrayList<>();
        for (Object e : recorder.events()) if (type.isInstance(e)) out.add(type.cast(e));
        return out;
    }

    String tree() {
        return TreePrinter.print(engine.goal());
    }

    static EngineFixture ofFiles(ScriptPolicy policy, Path... files) {
        return new EngineFixture(new ModelLoader().load(List.of(files)), policy);
    }

    /** Starts the goal with inputs given as JS expressions. */
    Node start(String goalId, Map<String, String> inputs) {
        TaskClass goal = loaded.modelSet().findById(goalId);
        Map<String, Object> values = new LinkedHashMap<>();
        inputs.forEach((k, v) -> values.put(k, runtime.evalGlobal(v, "input " + k)));
        return engine.start(goal, values);
    }

    Node start(String goalId) {
        return start(goalId, Map.of());
    }

    /** Steps until the engine breaks down, waits, finishes or hits the step limit. */
    StepResult run() {
        return engine.runUntilStopped();
    }

    List<String> executedTasks() {
        List<String> out = new ArrayList<>();
        for (Node n : engine.executed()) out.add(n.taskId());
        return out;
    }

    Object js(String expression) {
        return runtime.toJava(runtime.evalGlobal(expression, "test"));
    }

    @Override
    public void close() {
        runtime.close();
    }
}
