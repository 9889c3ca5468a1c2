package org.reknit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.reknit.api.RunOptions;
import org.reknit.api.RunReport;
import org.reknit.scenario.ScenarioParser;
import org.reknit.api.Session;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;

/** Issue 11: the recursive Loop.xml (fidelity-cases) runs to its step limit and its report is written as JSON. */
class DeepTreeReportTest {
    @Test
    void theReportOfARecursiveRecipeIsWrittenWithItsTreeCut() {
        Path dir = Path.of("../shared/corpus/fidelity-cases");
        Assumptions.assumeTrue(Files.isDirectory(dir), "the shared corpus " + dir.toAbsolutePath() + " is absent");
        LoadResult loaded = new ModelLoader().load(List.of(dir.resolve("Loop.xml")));
        try (Session s = Session.open(loaded, ScenarioParser.parse(dir.resolve("Loop.scenario.json")), RunOptions.defaults())) {
            RunReport report = s.run();
            assertEquals(5_000, report.executed().size());
            String json = ReportOutput.toJson(report);
            assertTrue(json.contains("\"omitted\""), "the tree stops at its depth bound");
            RunReport.TreeNode n = report.tree();
            int depth = 0;
            while (!n.children().isEmpty()) {
                n = n.children().get(n.children().size() - 1);
                depth++;
            }
            assertEquals("omitted", n.status());
            assertTrue(depth > 100 && depth < 1_000, "depth " + depth);
        }
    }
}
