package org.reknit.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;

import org.reknit.api.ModelValidation;
import org.reknit.model.load.LoadResult;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.ScriptPolicy;
import org.reknit.script.ScriptRuntime;

/** Commands that take model files load them the same way: checked with a sandboxed runtime, errors printed located. */
final class CheckedModels {
    private CheckedModels() { }

    /** The models, or null after their diagnostics were printed on {@code err} (the command then exits 2). */
    static LoadResult loadOrReport(List<Path> files, PrintWriter err) {
        LoadResult loaded;
        try (ScriptRuntime checker = new GraalScriptRuntime(ScriptPolicy.sandboxed())) {
            loaded = ModelValidation.validate(files, checker);
        }
        if (!loaded.ok()) {
            DiagnosticPrinter.printText(loaded.diagnostics(), err);
            return null;
        }
        return loaded;
    }
}
