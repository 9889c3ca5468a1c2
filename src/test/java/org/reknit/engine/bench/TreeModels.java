package org.reknit.engine.bench;

/**
 * Generates balanced task trees as CEA-2018 XML: every node of the tree is its own task class (so a tree
 * of 5,461 nodes is a model of 5,461 tasks), each inner task has one recipe with {@code branching} steps.
 * {@code scripted} leaves carry a precondition, a postcondition and a grounding script over a JS counter;
 * bare leaves are script-less primitives, which isolates the engine's own bookkeeping from JavaScript.
 */
final class TreeModels {
    private TreeModels() { }

    static int nodes(int branching, int depth) {
        int n = 0;
        int level = 1;
        for (int d = 0; d <= depth; d++) {
            n += level;
            level *= branching;
        }
        return n;
    }

    static String balanced(int branching, int depth, boolean scripted) {
        StringBuilder xml = new StringBuilder(64 * nodes(branching, depth));
        xml.append("<taskModel about=\"urn:reknit:bench:tree\" xmlns=\"http://ce.org/cea-2018\">\n");
        if (scripted) xml.append("<script init=\"true\">var world = { count: 0 };</script>\n");
        task(xml, "T", branching, depth, scripted);
        xml.append("</taskModel>\n");
        return xml.toString();
    }

    /** One recipe of {@code width} primitive steps: the worst case for scanning siblings and predecessors. */
    static String wide(int width, boolean scripted) {
        StringBuilder xml = new StringBuilder(80 * width);
        xml.append("<taskModel about=\"urn:reknit:bench:wide\" xmlns=\"http://ce.org/cea-2018\">\n");
        if (scripted) xml.append("<script init=\"true\">var world = { count: 0 };</script>\n");
        xml.append("<task id=\"T\"><subtasks id=\"T_r\">");
        for (int i = 0; i < width; i++) xml.append("<step name=\"s").append(i).append("\" task=\"T_").append(i).append("\"/>");
        xml.append("</subtasks></task>\n");
        for (int i = 0; i < width; i++) task(xml, "T_" + i, 1, 0, scripted);
        xml.append("</taskModel>\n");
        return xml.toString();
    }

    private static void task(StringBuilder xml, String id, int branching, int depth, boolean scripted) {
        if (depth == 0) {
            xml.append("<task id=\"").append(id).append("\">");
            if (scripted) {
                xml.append("<precondition>world.count &gt;= 0</precondition>")
                        .append("<postcondition>world.count &gt; 0</postcondition>")
                        .append("<script>world.count++;</script>");
            }
            xml.append("</task>\n");
            return;
        }
        xml.append("<task id=\"").append(id).append("\"><subtasks id=\"").append(id).append("_r\">");
        for (int i = 0; i < branching; i++) {
            xml.append("<step name=\"s").append(i).append("\" task=\"").append(id).append('_').append(i).append("\"/>");
        }
        xml.append("</subtasks></task>\n");
        for (int i = 0; i < branching; i++) task(xml, id + "_" + i, branching, depth - 1, scripted);
    }
}
