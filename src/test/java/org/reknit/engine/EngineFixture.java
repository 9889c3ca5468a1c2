package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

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
        this.loaded = loaded;
        assertTrue(loaded.ok(), () -> "model does not load: " + loaded.diagnostics());
        this.runtime = new GraalScriptRuntime(policy);
        events.subscribe(recorder);
        this.engine = new Engine(loaded.modelSet(), runtime, events, EngineOptions.defaults());
        engine.runInitScripts();
    }

    static EngineFixture ofXml(String xml) {
        return new EngineFixture(new ModelLoader().loadString("test.xml", xml), ScriptPolicy.sandboxed());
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
        while (true) {
            StepResult r = engine.step();
            if (r instanceof StepResult.Executed || r instanceof StepResult.Progressed) continue;
            return r;
        }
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
