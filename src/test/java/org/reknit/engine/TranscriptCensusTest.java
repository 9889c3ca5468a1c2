package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.lang.reflect.Method;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;

/**
 * Keeps docs/ENGINE.md's table of the 37 comparable transcripts true: every transcript of the corpus is either
 * in it or in the list of those that are not comparable; every row names tests that exist; at least 35 agree.
 */
class TranscriptCensusTest {
    private static final Path DISCO = Path.of("../shared/corpus/disco-transcripts");
    private static final Path CETASK = Path.of("../shared/corpus/cetask-transcripts");
    private static final Pattern ROW = Pattern.compile("^\\| (\\d+) \\| (\\w+) \\| ([DC])[^|]*\\| ([^|]+) \\| ([^|]+) \\|$");
    private static final Pattern TEST = Pattern.compile("`(\\w+)\\.(\\w+)\\*?`");

    record Row(String name, String log, boolean agrees, String tests) { }

    private static String engineDoc() throws IOException {
        return Files.readString(Path.of("docs/ENGINE.md"));
    }

    private static List<Row> rows() throws IOException {
        String doc = engineDoc();
        String table = doc.substring(doc.indexOf("The 37 comparable transcripts"), doc.indexOf("Not comparable ("));
        List<Row> out = new ArrayList<>();
        for (String line : table.split("\n")) {
            Matcher m = ROW.matcher(line.strip());
            if (m.matches()) out.add(new Row(m.group(2), m.group(3), m.group(4).strip().equals("yes"), m.group(5)));
        }
        return out;
    }

    private static Set<String> notComparable() throws IOException {
        String doc = engineDoc();
        int from = doc.indexOf("Not comparable (");
        String para = doc.substring(from, doc.indexOf("\n\n", from));
        Set<String> out = new TreeSet<>();
        for (Matcher m = Pattern.compile("\\b([A-Z][A-Za-z]+\\d?)\\b(?=[,)]| \\()").matcher(para.substring(para.indexOf(':') + 1)); m.find(); ) {
            out.add(m.group(1));
        }
        return out;
    }

    private static Set<String> names(Path dir) throws IOException {
        try (Stream<Path> files = Files.list(dir)) {
            return files.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".test"))
                    .map(n -> n.substring(0, n.length() - ".test".length())).collect(Collectors.toCollection(TreeSet::new));
        }
    }

    @Test
    void thirtySevenComparableAtLeastThirtyFiveAgree() throws IOException {
        List<Row> rows = rows();
        assertEquals(37, rows.size(), rows::toString);
        assertEquals(37, rows.stream().map(Row::name).distinct().count());
        long agree = rows.stream().filter(Row::agrees).count();
        assertTrue(agree >= 35, "only " + agree + " agree");
        String doc = engineDoc();
        assertTrue(doc.contains(agree + " of the 37 agree"), "the text says how many agree: " + agree);
    }

    @Test
    void everyCorpusTranscriptIsEitherComparableOrExcludedWithItsReason() throws IOException {
        assumeTrue(Files.isDirectory(DISCO) && Files.isDirectory(CETASK), "the shared corpus is absent: skipped");
        List<Row> rows = rows();
        Set<String> disco = names(DISCO);
        Set<String> cetask = names(CETASK);
        Set<String> excluded = notComparable();
        for (Row r : rows) {
            if (r.log().equals("D")) assertTrue(disco.contains(r.name()), r.name() + " is no Disco transcript");
            else if (!r.name().equals("GHIJ")) assertTrue(cetask.contains(r.name()), r.name() + " is no CETask transcript");
        }
        Set<String> discoListed = rows.stream().filter(r -> r.log().equals("D")).map(Row::name).collect(Collectors.toCollection(TreeSet::new));
        Set<String> rest = new TreeSet<>(disco);
        rest.removeAll(discoListed);
        assertEquals(rest, excluded, "the Disco transcripts not in the table are exactly those listed as not comparable");
        Set<String> cetaskListed = rows.stream().filter(r -> r.log().equals("C")).map(Row::name).collect(Collectors.toSet());
        assertTrue(cetaskListed.containsAll(cetask), "every CETask transcript is comparable");
        assertTrue(Files.isRegularFile(Path.of("../shared/corpus/disco-models/task/GHIJ.xml")));
    }

    @Test
    void everyRowNamesTestsThatExist() throws Exception {
        for (Row r : rows()) {
            Matcher m = TEST.matcher(r.tests());
            int found = 0;
            while (m.find()) {
                String cls = m.group(1).equals("CetaskTranscriptsTest") ? "org.reknit.cli." + m.group(1) : "org.reknit.engine." + m.group(1);
                String prefix = m.group(2);
                Method[] methods = Class.forName(cls).getDeclaredMethods();
                boolean exists = Arrays.stream(methods).anyMatch(x -> x.getName().startsWith(prefix)
                        && x.isAnnotationPresent(Test.class));
                assertTrue(exists, r.name() + ": no test " + cls + "." + prefix + "*");
                found++;
            }
            assertTrue(found > 0, r.name() + " names no test");
        }
    }
}
