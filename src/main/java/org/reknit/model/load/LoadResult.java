package org.reknit.model.load;

import java.util.List;
import java.util.Map;
import org.reknit.model.Diagnostic;
import org.reknit.model.ModelSet;
import org.reknit.model.TaskModel;

/**
 * What loading gave: the models that could be read (possibly with errors in them), every diagnostic in
 * file order, and the models as one set. Use the models only when {@link #ok()}.
 */
public record LoadResult(List<TaskModel> models, List<Diagnostic> diagnostics, ModelSet modelSet,
                         Map<String, String> digests) {
    /**
     * @param models      the models read, in load order
     * @param diagnostics every problem found, in file order
     * @param modelSet    the models as one set
     * @param digests     each document's name to the SHA-256 (hex) of its text and companion properties, as
     *                    loaded (a session's snapshot names its models by them); empty when not known
     */
    public LoadResult {
        models = List.copyOf(models);
        diagnostics = List.copyOf(diagnostics);
        // ModelDigests is unmodifiable already, and works them out only when asked (snapshots).
        digests = digests instanceof ModelDigests ? digests
                : java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(digests));
    }

    /** Without digests (models not read by {@link ModelLoader}). */
    public LoadResult(List<TaskModel> models, List<Diagnostic> diagnostics, ModelSet modelSet) {
        this(models, diagnostics, modelSet, Map.of());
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
