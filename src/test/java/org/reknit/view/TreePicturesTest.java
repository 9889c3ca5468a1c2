package org.reknit.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import javax.xml.parsers.DocumentBuilderFactory;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.api.RunOptions;
import org.reknit.api.RunReport;
import org.reknit.scenario.ScenarioParser;
import org.reknit.api.Session;
import org.reknit.cli.Main;
import org.reknit.engine.NodeStatus;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.w3c.dom.Document;

/** The pictures of a run: the tree as SVG and DOT, the whole run as one HTML page. */
class TreePicturesTest {
    private static final Path DOOR = Path.of("models", "door.xml");
    private static final Path DOOR_SCENARIO = Path.of("models", "door.scenario.json");

    /** The door, repaired; the recorder subscribed before the run, as the command line does. */
    static Picture door() {
        LoadResult loaded = new ModelLoader().load(List.of(DOOR));
        try (Session s = Session.open(loaded, ScenarioParser.parse(DOOR_SCENARIO), RunOptions.defaults())) {
            RunRecorder recorder = new RunRecorder(() -> s.engine().goal());
            s.subscribe(recorder);
            RunReport report = s.run();
            return new Picture(TreeShot.of(s.engine().goal()), recorder, report,
                    TreePictures.render(TreePictures.Format.SVG, s.engine().goal(), recorder, report),
                    TreePictures.render(TreePictures.Format.DOT, s.engine().goal(), recorder, report),
                    TreePictures.render(TreePictures.Format.HTML, s.engine().goal(), recorder, report));
        }
    }

    record Picture(TreeShot tree, RunRecorder run, RunReport report, String svg, String dot, String html) { }

    @Test
    void theSvgIsWellFormedWithABoxPerTaskColouredByStatusAndTheRepairStepsMarked() throws Exception {
        Picture p = door();
        assertEquals(9, p.tree().items().size(), "Transport, its 2 steps, navigate's 3 and the 2 repair steps, putdown");
        Document svg = parse(p.svg());
        assertEquals("svg", svg.getDocumentElement().getTagName());
        assertEquals(9, count(p.svg(), "<g class=\"task "), "a box per task");
        assertEquals(2, count(p.svg(), " repair-step\""), "the plan's two steps are drawn as repair steps");
        assertTrue(p.svg().contains("+ unlock(door1) (repair 1)"), "repair steps carry their action and repair number");
        assertTrue(p.svg().contains("fill=\"" + StatusColours.fill(NodeStatus.SUCCEEDED) + "\""), "the goal is drawn as succeeded");
        assertTrue(p.svg().contains("post T"), "condition marks are shown");
        assertEquals(8, count(p.svg(), "<path d="), "an edge per parent-child pair");
    }

    @Test
    void theDotHasTheSameNodesAndEdges() {
        Picture p = door();
        assertEquals(9, count(p.dot(), Pattern.compile("^  n\\d+ \\[label=", Pattern.MULTILINE)));
        assertEquals(8, count(p.dot(), Pattern.compile("^  n\\d+ -> n\\d+;", Pattern.MULTILINE)));
        assertTrue(p.dot().contains("style=\"rounded,filled,dashed\""), "repair steps are dashed");
        assertTrue(p.dot().startsWith("digraph tree {") && p.dot().trim().endsWith("}"));
    }

    @Test
    void theHtmlPageHasTheTimelineAndEachBreakdownWithItsTreesStateCandidatesCallsAndSplice() {
        Picture p = door();
        String html = p.html();
        assertEquals(1, p.run().breakdowns().size());
        RunRecorder.RecordedBreakdown b = p.run().breakdowns().get(0);
        assertTrue(b.title().startsWith("precondition breakdown at Transport/navigate/walkthrough"), b.title());
        assertTrue(b.state().contains("locked(door1)"), String.valueOf(b.state()));
        assertFalse(b.candidates().isEmpty());
        assertTrue(b.calls().stream().anyMatch(c -> c.contains("found: unlock(door1), open(door1)")), String.valueOf(b.calls()));
        assertTrue(b.before() != null && b.after() != null);
        assertEquals(b.before().items().size() + 2, b.after().items().size(), "the splice added the plan's two steps");
        assertTrue(html.contains("<details class=\"breakdown\" id=\"breakdown-1\" open>"), "the breakdown is expandable");
        assertTrue(html.contains("Tree when it broke") && html.contains("Tree after the splice"));
        assertEquals(3, count(html, "<svg "), "the final tree and the two trees of the breakdown");
        assertTrue(html.contains("world event &quot;wind&quot;"), "the timeline shows the world event");
        assertTrue(html.contains("class=\"outcome succeeded\""));
        assertFalse(html.contains("src=\"http") || html.contains("href=\"http") || html.contains("<script"),
                "one self-contained page: nothing to fetch, nothing to run");
    }

    @Test
    void aDeepTreeIsTakenWithoutRecursionAndCutWithACount() {
        // A chain deeper than any Java stack, as a recursive recipe makes: built as data, drawn without recursion.
        java.util.List<TreeShot.Item> chain = new java.util.ArrayList<>();
        for (int i = 0; i < 200_000; i++) {
            chain.add(new TreeShot.Item(i - 1, i, "Loop", "Loop", NodeStatus.STARTED, List.of(), "loop", 0, false));
        }
        TreeShot deep = new TreeShot(chain, 0);
        double[] x = SvgTree.layout(deep);
        assertEquals(200_000, x.length);
        assertTrue(SvgTree.render(new TreeShot(chain.subList(0, 50), 12), "deep").contains("12 more tasks not drawn"));
    }

    @Test
    void textFromModelsIsEscaped() {
        assertEquals("&lt;script&gt;a&amp;b &quot;c&quot; &#39;d&#39;", Markup.xml("<script>a&b \"c\" 'd'"));
        assertEquals("a\\\"b\\\\c\\nd", Markup.dot("a\"b\\c\nd"));
    }

    @Test
    void theCommandLineWritesThePictureTheFileNameAsksForAndRefusesOthers(@TempDir Path dir) throws Exception {
        for (String name : List.of("door.svg", "door.dot", "door.html")) {
            Path file = dir.resolve("pictures").resolve(name);
            StringWriter err = new StringWriter();
            int code = Main.run(new String[] {"run", DOOR.toString(), "--scenario", DOOR_SCENARIO.toString(), "--json",
                    "--tree", file.toString()}, new PrintWriter(new StringWriter()), new PrintWriter(err));
            assertEquals(0, code, err.toString());
            assertTrue(Files.size(file) > 500, name);
        }
        assertTrue(Files.readString(dir.resolve("pictures/door.dot")).startsWith("digraph"));
        StringWriter err = new StringWriter();
        int code = Main.run(new String[] {"run", DOOR.toString(), "--scenario", DOOR_SCENARIO.toString(),
                "--tree", dir.resolve("door.png").toString()}, new PrintWriter(new StringWriter()), new PrintWriter(err));
        assertEquals(2, code);
        assertTrue(err.toString().contains("name a file ending in .svg, .dot or .html"), err.toString());
    }

    private static Document parse(String xml) throws Exception {
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
        f.setNamespaceAware(true);
        return f.newDocumentBuilder().parse(new java.io.ByteArrayInputStream(xml.getBytes(java.nio.charset.StandardCharsets.UTF_8)));
    }

    static int count(String text, String needle) {
        int n = 0;
        for (int i = text.indexOf(needle); i >= 0; i = text.indexOf(needle, i + needle.length())) n++;
        return n;
    }

    private static int count(String text, Pattern p) {
        Matcher m = p.matcher(text);
        int n = 0;
        while (m.find()) n++;
        return n;
    }
}
