package org.reknit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import javax.xml.parsers.DocumentBuilderFactory;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code status FILE} in the console draws the tree that {@code status} prints (the errand dialogue after its
 * repair: the goal, the done fetch, the two repair steps and the two steps still to come).
 */
class ConsolePictureTest {
    private static final String AFTER_REPAIR = "load models/errand.xml\ntask Deliver / world.door\nyes\n";

    @Test
    void statusWithAFileDrawsTheTreeAsSvgDotOrHtml(@TempDir Path dir) throws Exception {
        String log = ConsoleReplay.replay(AFTER_REPAIR + "status " + dir.resolve("tree.svg") + "\nstatus " + dir.resolve("tree.dot")
                + "\nstatus " + dir.resolve("sub/tree.html") + "\nquit\n", Path.of(""));
        assertTrue(log.contains("    # Drew the tree in " + dir.resolve("tree.svg")), log);
        String svg = Files.readString(dir.resolve("tree.svg"));
        DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(dir.resolve("tree.svg").toFile());
        assertEquals(6, count(svg, "<g class=\"task "), "a box per task, as status prints six lines:\n" + log);
        assertEquals(2, count(svg, " repair-step\""), "the two repair steps");
        assertTrue(svg.contains("status: focus Deliver"), "the title names the focus");
        assertTrue(svg.contains("class=\"task status-done\""), "fetch is done");
        String dot = Files.readString(dir.resolve("tree.dot"));
        assertEquals(6, count(dot, "[label="));
        assertEquals(5, count(dot, " -> "));
        String html = Files.readString(dir.resolve("sub/tree.html"));
        assertTrue(html.startsWith("<!DOCTYPE html>") && html.contains("id=\"final-tree\"") && html.contains("<svg"), html);
    }

    @Test
    void aFileOfAnotherKindOrNoTasksDrawsNothingAndSaysWhy(@TempDir Path dir) throws IOException {
        String log = ConsoleReplay.replay("status " + dir.resolve("empty.svg") + "\n" + AFTER_REPAIR
                + "status " + dir.resolve("tree.png") + "\nquit\n", Path.of(""));
        assertTrue(log.contains("    No current tasks."), log);
        assertTrue(log.contains("WARNING: status " + dir.resolve("tree.png") + ": name a file ending in .svg, .dot or .html"), log);
        assertFalse(Files.exists(dir.resolve("empty.svg")));
        assertFalse(Files.exists(dir.resolve("tree.png")));
    }

    private static int count(String text, String part) {
        Matcher m = Pattern.compile(Pattern.quote(part)).matcher(text);
        int n = 0;
        while (m.find()) n++;
        return n;
    }
}
