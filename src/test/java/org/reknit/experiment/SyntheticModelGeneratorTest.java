package org.reknit.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;
import org.xml.sax.InputSource;

class SyntheticModelGeneratorTest {
    private static final Shape SMALL = Shape.parse("3x3x3");
    private final SyntheticModelGenerator generator = new SyntheticModelGenerator();

    @Test
    void sameSeedGivesTheSameTrialAndAnotherSeedAnotherOne() {
        GeneratedTrial a = generator.generate(SMALL, 0.5, 7, 42L);
        GeneratedTrial b = generator.generate(SMALL, 0.5, 7, 42L);
        assertEquals(a.modelXml(), b.modelXml());
        assertEquals(a.scenarioJson(), b.scenarioJson());
        assertEquals(a.seed(), b.seed());
        GeneratedTrial c = generator.generate(SMALL, 0.5, 8, 42L);
        GeneratedTrial d = generator.generate(SMALL, 0.5, 7, 43L);
        assertNotEquals(a.modelXml(), c.modelXml());
        assertNotEquals(a.modelXml(), d.modelXml());
    }

    @Test
    void modelIsWellFormedInTheStandardAndSymbolicNamespaces() throws Exception {
        Document doc = parse(generator.generate(SMALL, 1.0, 3, 1L).modelXml());
        Element root = doc.getDocumentElement();
        assertEquals("taskModel", root.getLocalName());
        assertEquals("http://ce.org/cea-2018", root.getNamespaceURI());
        assertFalse(root.getAttribute("about").isBlank());
        NodeList worlds = doc.getElementsByTagNameNS("urn:reknit:symbolic:1", "world");
        assertEquals(1, worlds.getLength());
        assertEquals("s", worlds.item(0).getPrefix());
        NodeList tasks = doc.getElementsByTagNameNS("http://ce.org/cea-2018", "task");
        assertEquals(1 + 3 + 9 + 27, tasks.getLength());
        int twins = 0;
        for (String element : List.of("precondition", "postcondition", "applicable")) {
            NodeList conditions = doc.getElementsByTagNameNS("http://ce.org/cea-2018", element);
            for (int i = 0; i < conditions.getLength(); i++) {
                Element c = (Element) conditions.item(i);
                assertTrue(c.hasAttributeNS("urn:reknit:symbolic:1", "strips"), element + " without twin at p=1");
                twins++;
            }
        }
        assertTrue(twins > 27, "every primitive has a postcondition, every recipe an applicability");
    }

    @Test
    void levelZeroLeavesNoSymbolicConditionAnywhere() {
        for (int trial = 0; trial < 20; trial++) {
            String xml = generator.generate(SMALL, 0.0, trial, 5L).modelXml();
            assertFalse(xml.contains("s:strips"), "trial " + trial);
            assertTrue(xml.contains("<s:fluent"), "the world is still declared");
        }
    }

    @Test
    void theLevelChangesOnlyTheTwinsAndAHigherLevelKeepsASuperset() {
        for (int trial = 0; trial < 10; trial++) {
            GeneratedTrial low = generator.generate(SMALL, 0.25, trial, 9L);
            GeneratedTrial high = generator.generate(SMALL, 0.75, trial, 9L);
            assertEquals(withoutTwins(low.modelXml()), withoutTwins(high.modelXml()));
            assertEquals(low.scenarioJson(), high.scenarioJson());
            assertTrue(twinLines(high.modelXml()).containsAll(twinLines(low.modelXml())), "trial " + trial);
        }
    }

    @Test
    void theShareOfTwinsFollowsTheLevel() {
        String xml = generator.generate(Shape.parse("3x4x5"), 0.5, 0, 11L).modelXml();
        int conditions = count(xml, "</precondition>") + count(xml, "</postcondition>") + count(xml, "</applicable>");
        double share = (double) count(xml, "s:strips=") / conditions;
        assertTrue(share > 0.45 && share < 0.55, "share of twins " + share);
    }

    @Test
    void everyGeneratedModelLoadsWithoutErrors() {
        org.reknit.model.load.ModelLoader loader = new org.reknit.model.load.ModelLoader();
        for (Shape shape : List.of(SMALL, Shape.parse("1x5x4"), Shape.parse("2x2x1"), Shape.parse("2x3x2"))) {
            for (double level : new double[] {0, 0.5, 1}) {
                for (int trial = 0; trial < 3; trial++) {
                    GeneratedTrial t = generator.generate(shape, level, trial, 1L);
                    var result = loader.loadString(t.name() + ".xml", t.modelXml());
                    assertTrue(result.ok(), shape + " p=" + level + " " + t.name() + ": " + result.errors());
                }
            }
        }
    }

    @Test
    void largestPaperShapeStaysWithinTheLoaderFileBound() {
        GeneratedTrial t = generator.generate(Shape.parse("2x5x6"), 1.0, 0, 1L);
        assertEquals(15625, t.primitiveCount());
        assertTrue(t.modelXml().length() < 10L * 1024 * 1024, "size " + t.modelXml().length());
    }

    @Test
    void undisturbedRunSucceeds() throws Exception {
        for (Shape shape : List.of(SMALL, Shape.parse("1x4x3"), Shape.parse("2x2x1"), Shape.parse("3x2x3"))) {
            // The level changes only s:strips attributes, which the procedural run never reads.
            for (double level : new double[] {0.5}) {
                for (int trial = 0; trial < 6; trial++) {
                    GeneratedTrial t = generator.generate(shape, level, trial, 3L);
                    try (WorldSimulator sim = new WorldSimulator(t.modelXml(), t.undisturbedScenarioJson())) {
                        WorldSimulator.Result r = sim.run();
                        assertEquals(TrialBreakdown.NONE, r.kind(), shape + " " + t.name() + " broke at " + r.task());
                        assertEquals(t.primitiveCount(), r.executed().size());
                    }
                }
            }
        }
    }

    @Test
    void theDisturbanceCausesTheIntendedBreakdownAndEveryKindOccurs() throws Exception {
        for (Shape shape : List.of(SMALL, Shape.parse("1x4x3"), Shape.parse("2x3x2"))) {
            Set<TrialBreakdown> seen = EnumSet.noneOf(TrialBreakdown.class);
            for (int trial = 0; trial < 30; trial++) {
                GeneratedTrial t = generator.generate(shape, 1.0, trial, 2L);
                try (WorldSimulator sim = new WorldSimulator(t.modelXml(), t.scenarioJson())) {
                    WorldSimulator.Result r = sim.run();
                    String where = shape + " " + t.name() + " " + t.disturbance();
                    assertEquals(t.intendedKind(), r.kind(), where);
                    assertEquals(t.brokenTaskId(), r.task(), where);
                    assertFalse(r.discoWouldRetry(), "Disco would retry another recipe: " + where);
                    seen.add(r.kind());
                }
            }
            assertEquals(EnumSet.of(TrialBreakdown.PRECONDITION, TrialBreakdown.APPLICABILITY,
                    TrialBreakdown.POSTCONDITION), seen, shape.toString());
        }
    }

    @Test
    void writeTrialWritesTheModelAndItsScenario(@TempDir Path dir) throws Exception {
        Path model = generator.writeTrial(dir, SMALL, 0.5, 4, 1L);
        assertEquals(dir.resolve("trial-4.xml"), model);
        GeneratedTrial t = generator.generate(SMALL, 0.5, 4, 1L);
        assertEquals(t.modelXml(), Files.readString(model));
        String scenario = Files.readString(dir.resolve("trial-4.scenario.json"));
        assertEquals(t.scenarioJson(), scenario);
        var json = new com.fasterxml.jackson.databind.ObjectMapper().readTree(scenario);
        assertEquals("T0", json.get("goal").asText());
        assertEquals("disturbance", json.get("events").get(0).get("label").asText());
        assertTrue(json.get("repair").get("enabled").asBoolean());
        assertEquals(10, json.get("repair").get("maxRepairs").asInt());
    }

    @Test
    void levelsOutsideTheUnitIntervalAreRejected() {
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> generator.generate(SMALL, 1.5, 0, 1L));
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> generator.generate(SMALL, Double.NaN, 0, 1L));
    }

    private static Document parse(String xml) throws Exception {
        DocumentBuilderFactory factory = DocumentBuilderFactory.newInstance();
        factory.setNamespaceAware(true);
        return factory.newDocumentBuilder().parse(new InputSource(new StringReader(xml)));
    }

    private static String withoutTwins(String xml) {
        return xml.replaceAll(" s:strips=\"[^\"]*\"", "").replaceAll("about=\"[^\"]*\"", "");
    }

    private static Set<String> twinLines(String xml) {
        Set<String> out = new TreeSet<>();
        String[] lines = xml.split("\n");
        String task = "";
        for (String line : lines) {
            Matcher m = Pattern.compile("<(task|subtasks) id=\"([^\"]+)\"").matcher(line);
            if (m.find()) task = m.group(2);
            if (line.contains("s:strips")) out.add(task + " " + line.substring(0, line.indexOf('>')));
        }
        return out;
    }

    private static int count(String text, String needle) {
        int n = 0;
        for (int i = text.indexOf(needle); i >= 0; i = text.indexOf(needle, i + 1)) n++;
        return n;
    }
}
