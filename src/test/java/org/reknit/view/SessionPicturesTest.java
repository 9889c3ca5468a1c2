package org.reknit.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import javax.xml.parsers.DocumentBuilderFactory;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.api.RunOptions;
import org.reknit.api.RunReport;
import org.reknit.api.Session;
import org.reknit.engine.EngineEvents;
import org.reknit.model.load.ModelLoader;
import org.reknit.scenario.ScenarioParser;

/** The pictures of a session from the API: the live tree during the run, the final tree and the run's page after it. */
class SessionPicturesTest {
    @Test
    void anEmbedderDrawsTheTreeWhenItBreaksAndTheWholeRunAfterwards(@TempDir Path dir) throws Exception {
        List<String> atBreakdown = new ArrayList<>();
        RunReport report;
        SessionPictures pictures;
        try (Session session = Session.open(new ModelLoader().load(List.of(Path.of("models/door.xml"))),
                ScenarioParser.parse(Path.of("models/door.scenario.json")), RunOptions.defaults())) {
            pictures = SessionPictures.watch(session);
            SessionPictures live = pictures;
            session.subscribe(e -> {
                if (e instanceof EngineEvents.BreakdownDetected) atBreakdown.add(live.tree(TreePictures.Format.SVG, "broken"));
            });
            report = session.run();
            for (String name : List.of("tree.svg", "tree.dot", "run.html")) pictures.write(dir.resolve(name), report);
            assertThrows(IllegalArgumentException.class, () -> live.write(dir.resolve("tree.png"), report));
            assertThrows(IllegalArgumentException.class, () -> live.tree(TreePictures.Format.HTML, "no report"));
        }
        assertEquals(1, atBreakdown.size());
        assertEquals(0, count(atBreakdown.get(0), " repair-step\""), "drawn live, before the splice");
        assertTrue(atBreakdown.get(0).contains("<title>broken</title>"));
        String svg = Files.readString(dir.resolve("tree.svg"));
        DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(dir.resolve("tree.svg").toFile());
        assertEquals(9, count(svg, "<g class=\"task "), "the final tree, with the two repair steps");
        assertEquals(2, count(svg, " repair-step\""));
        assertEquals(8, count(Files.readString(dir.resolve("tree.dot")), " -> "));
        String html = Files.readString(dir.resolve("run.html"));
        assertTrue(html.contains("id=\"breakdown-1\"") && html.contains("id=\"timeline\""), "the whole run's page");
        assertEquals(1, pictures.recorder().breakdowns().size());
    }

    @Test
    void severalTopLevelPlansAreDrawnSideBySide() {
        try (Session session = Session.open(new ModelLoader().load(List.of(Path.of("models/door.xml"))),
                ScenarioParser.parse(Path.of("models/door.scenario.json")), RunOptions.defaults())) {
            session.run();
            TreeShot two = TreeShot.of(List.of(session.engine().goal(), session.engine().goal()));
            TreeShot one = TreeShot.of(session.engine().goal());
            assertEquals(2 * one.items().size(), two.items().size());
            assertEquals(-1, two.items().get(one.items().size()).parent(), "the second tree has its own root");
            double[] x = SvgTree.layout(two);
            for (int i = 0; i < one.items().size(); i++) assertTrue(x[one.items().size() + i] > x[i], "each box of the second tree is right of its twin");
        }
    }

    private static int count(String text, String part) {
        int n = 0;
        for (int i = text.indexOf(part); i >= 0; i = text.indexOf(part, i + 1)) n++;
        return n;
    }
}
