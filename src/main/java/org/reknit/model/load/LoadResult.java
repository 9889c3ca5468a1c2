package org.reknit.model.load;

import java.util.List;
import org.reknit.model.Diagnostic;
import org.reknit.model.ModelSet;
import org.reknit.model.TaskModel;

/**
 * What loading gave: the models that could be read (possibly with errors in them), every diagnostic in
 * file order, and the models as one set. Use the models only when {@link #ok()}.
 */
public record LoadResult(List<TaskModel> models, List<Diagnostic> diagnostics, ModelSet modelSet) {
    public LoadResult {
        models = List.copyOf(models);
        diagnostics = List.copyOf(diagnostics);
    }

    /** No errors (warnings allowed). */
    public boolean ok() {
        return diagnostics.stream().noneMatch(Diagnostic::isError);
    }

    public List<Diagnostic> errors() {
        return diagnostics.stream().filter(Diagnostic::isError).toList();
    }

    public List<Diagnostic> warnings() {
        return diagnostics.stream().filter(d -> !d.isError()).toList();
    }
}
