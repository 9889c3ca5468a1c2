package org.reknit.api;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.function.Supplier;
import org.reknit.model.Diagnostic;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.ScriptPolicy;
import org.reknit.script.ScriptRuntime;
import org.reknit.world.OperatorWarnings;

/**
 * Full validation of model files: the loader's schema and meaning passes, then the JavaScript syntax pass.
 * {@code reknit validate} uses it; {@code reknit run} can too, before executing anything.
 */
public final class ModelValidation {
    private final Supplier<ScriptRuntime> runtimes;

    /** Validation with a sandboxed GraalJS runtime for the syntax pass. */
    public ModelValidation() {
        this(() -> new GraalScriptRuntime(ScriptPolicy.sandboxed()));
    }

    /**
     * Validation with runtimes of the caller's for the syntax pass.
     *
     * @param runtimes makes a runtime for each validation (it is closed after); null skips the JavaScript pass
     */
    public ModelValidation(Supplier<ScriptRuntime> runtimes) {
        this.runtimes = runtimes;
    }

    /**
     * Loads the files in order and checks them: schema, meaning, JavaScript syntax, planner operators.
     *
     * @param files the model files, in load order
     * @return the models and every diagnostic, sorted by file, line and column
     */
    public LoadResult validate(List<Path> files) {
        LoadResult loaded = new ModelLoader().load(files);
        if (runtimes == null || loaded.models().isEmpty()) return loaded;
        try (ScriptRuntime runtime = runtimes.get()) {
            return withScriptCheck(loaded, files, runtime);
        }
    }

    /**
     * Validation whose JavaScript pass uses a runtime the caller already has (and keeps open), which saves
     * starting a second JavaScript context. Nothing is run in it.
     *
     * @param files the model files, in load order
     * @param runtime the runtime that parses the models' scripts
     * @return the models and every diagnostic, sorted by file, line and column
     */
    public static LoadResult validate(List<Path> files, ScriptRuntime runtime) {
        return checkScripts(new ModelLoader().load(files), files, runtime);
    }

    /**
     * The passes after loading, for a caller that loads the files itself (so that its runtime can start on
     * another thread meanwhile).
     *
     * @param loaded what {@link ModelLoader#load(List)} gave for the files
     * @param files the model files, in load order
     * @param runtime the runtime that parses the models' scripts
     * @return the models and every diagnostic, sorted by file, line and column
     */
    public static LoadResult checkScripts(LoadResult loaded, List<Path> files, ScriptRuntime runtime) {
        return loaded.models().isEmpty() ? loaded : withScriptCheck(loaded, files, runtime);
    }

    private static LoadResult withScriptCheck(LoadResult loaded, List<Path> files, ScriptRuntime runtime) {
        List<Diagnostic> all = new ArrayList<>(loaded.diagnostics());
        all.addAll(new ScriptSyntaxCheck(runtime).check(loaded.models()));
        if (loaded.ok()) all.addAll(OperatorWarnings.check(loaded.modelSet()));
        List<String> order = files.stream().map(Path::toString).toList();
        all.sort(Comparator.comparingInt((Diagnostic d) -> {
            int i = order.indexOf(d.location().file());
            return i < 0 ? Integer.MAX_VALUE : i;
        }).thenComparingInt(d -> d.location().line()).thenComparingInt(d -> d.location().column()));
        return new LoadResult(loaded.models(), all, loaded.modelSet(), loaded.digests());
    }
}
