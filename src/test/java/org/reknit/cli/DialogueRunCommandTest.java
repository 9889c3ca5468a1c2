package org.reknit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code reknit run} of the corpus's dialogue models (Knock, Library): with a scenario of user turns they
 * reach the end (exit 0); without turns they end {@code waiting} (exit 1), saying what they wait for.
 */
class DialogueRunCommandTest {
    private static final Path DISCO = Path.of("../shared/corpus/disco-models/disco");
    private static final Path TURNS = Path.of("src/test/resources/org/reknit/api/dialogue");

    private record Run(int exit, String out, String err) { }

    private static Run run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int exit = Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
        return new Run(exit, out.toString(), err.toString());
    }

    /** The scenario with its "turns" left out, as a file of its own. */
    private static Path withoutTurns(Path scenario, Path dir) throws IOException {
        String json = Files.readString(scenario).replaceAll("(?s),\\s*\"turns\"\\s*:\\s*\\[.*?\\]\\s*(?=[,}])", "");
        Path out = dir.resolve(scenario.getFileName());
        Files.writeString(out, json);
        return out;
    }

    private static List<String> args(List<String> models, Path scenario) {
        List<String> out = new ArrayList<>(List.of("run"));
        for (String m : models) out.add(DISCO.resolve(m).toString());
        out.addAll(List.of("--scenario", scenario.toString(), "--trust-scripts", "--json"));
        return out;
    }

    @Test
    void knockAndLibraryReachTheEndWithTurnsAndWaitWithout(@TempDir Path dir) throws IOException {
        assumeTrue(Files.isDirectory(DISCO), "the Disco corpus is not beside the repository (../shared/corpus): skipped");
        for (var c : List.of(List.of("knock.scenario.json", "Disco.xml", "Knock.xml"), List.of("library.scenario.json", "Library.xml"))) {
            Path scenario = TURNS.resolve(c.get(0));
            List<String> models = c.subList(1, c.size());
            Run done = run(args(models, scenario).toArray(String[]::new));
            assertEquals(0, done.exit(), done.out() + done.err());
            assertTrue(done.out().contains("\"outcome\" : \"succeeded\"") || done.out().contains("\"outcome\": \"succeeded\""), done.out());
            Run waiting = run(args(models, withoutTurns(scenario, dir)).toArray(String[]::new));
            assertEquals(1, waiting.exit(), waiting.out() + waiting.err());
            assertTrue(waiting.out().contains("waiting"), waiting.out());
        }
    }
}
