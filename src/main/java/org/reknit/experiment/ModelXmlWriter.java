package org.reknit.experiment;

import java.util.Arrays;
import java.util.stream.Collectors;

/**
 * Writes a generated tree as a CEA-2018 document with the symbolic layer: one nullary fluent per fact,
 * procedural conditions over the JS object {@code world}, and an {@code s:strips} twin where the tree
 * kept one (for a primitive's precondition the twin also names the hidden requirement). The output is compact (one element per line) because the largest shapes have tens of
 * thousands of tasks and the loader bounds file size.
 */
final class ModelXmlWriter {
    static final String CEA_NAMESPACE = "http://ce.org/cea-2018";
    static final String SYMBOLIC_NAMESPACE = "urn:reknit:symbolic:1";

    private final SyntheticTree tree;
    private final StringBuilder out = new StringBuilder(1 << 16);

    ModelXmlWriter(SyntheticTree tree) {
        this.tree = tree;
    }

    String write(String about) {
        out.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        out.append("<taskModel xmlns=\"").append(CEA_NAMESPACE).append("\" xmlns:s=\"").append(SYMBOLIC_NAMESPACE)
                .append("\" about=\"").append(XmlText.escape(about)).append("\">\n");
        world();
        for (SyntheticTask task : tree.tasksInPreorder()) {
            if (task.primitive()) primitive(task);
            else compound(task);
        }
        initScript();
        out.append("</taskModel>\n");
        return out.toString();
    }

    private void world() {
        out.append("<s:world>\n");
        for (int f = 0; f < tree.factCount(); f++) {
            String fact = SyntheticTree.fact(f);
            out.append("<s:fluent atom=\"").append(fact).append("\" probe=\"world.").append(fact).append("\"/>\n");
        }
        out.append("</s:world>\n");
    }

    private void compound(SyntheticTask task) {
        out.append("<task id=\"").append(task.id).append("\">\n");
        for (int r = 0; r < task.applicability.size(); r++) {
            out.append("<subtasks id=\"").append(task.id).append("_r").append(r).append("\">\n");
            for (int s = 0; s < task.children.size(); s++) {
                out.append("<step name=\"s").append(s).append("\" task=\"").append(task.children.get(s).id)
                        .append("\"/>\n");
            }
            int[] facts = task.applicability.get(r);
            condition("applicable", facts, facts, task.applicabilityTwin.get(r));
            out.append("</subtasks>\n");
        }
        out.append("</task>\n");
    }

    private void primitive(SyntheticTask task) {
        out.append("<task id=\"").append(task.id).append("\">\n");
        if (task.hasPrecondition()) {
            condition("precondition", task.precondition, task.scriptRequirements(), task.preconditionTwin);
        }
        int[] effect = {task.effect};
        condition("postcondition", effect, effect, task.postconditionTwin);
        String set = "world." + SyntheticTree.fact(task.effect) + " = true;";
        String script = task.hasPrecondition() ? "if (" + js(task.scriptRequirements()) + ") " + set : set;
        out.append("<script>").append(XmlText.escape(script)).append("</script>\n");
        out.append("</task>\n");
    }

    private void condition(String element, int[] procedural, int[] symbolic, boolean twin) {
        out.append('<').append(element);
        if (twin) out.append(" s:strips=\"").append(strips(symbolic)).append('"');
        out.append('>').append(XmlText.escape(js(procedural))).append("</").append(element).append(">\n");
    }

    /**
     * A loop rather than an object literal: a literal with tens of thousands of properties takes the
     * JavaScript engine seconds to parse, longer than the script time bound.
     */
    private void initScript() {
        out.append("<script init=\"true\">var world = {}; for (var i = 0; i &lt; ").append(tree.factCount())
                .append("; i++) { world['f' + i] = i &lt; ").append(tree.initialFacts).append("; }</script>\n");
    }

    static String js(int[] facts) {
        return Arrays.stream(facts).mapToObj(f -> "world." + SyntheticTree.fact(f)).collect(Collectors.joining(" && "));
    }

    static String strips(int[] facts) {
        return Arrays.stream(facts).mapToObj(SyntheticTree::fact).collect(Collectors.joining(", "));
    }
}
