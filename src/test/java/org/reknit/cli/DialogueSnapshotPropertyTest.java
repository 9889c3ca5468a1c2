package org.reknit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.interaction.InteractionOptions;
import org.reknit.interaction.InteractionSnapshot;

/**
 * The snapshot property for dialogues (issue 13): for the golden console dialogue (models/errand.console) and
 * CETask's Guide transcripts, at every turn k, k commands, a snapshot through its JSON text, a restore into a
 * fresh console and the remaining commands print exactly the transcript of the uninterrupted dialogue. The
 * console's answers come from the focus, the proposal, the accepted and rejected plans, the repair bookkeeping
 * and the world, so any of them lost changes a line. And a second JVM ({@code reknit console} forked, its first
 * command {@code resume FILE}) goes on with the same lines.
 */
class DialogueSnapshotPropertyTest {
    private static final Path TRANSCRIPTS = Path.of("../shared/corpus/cetask-transcripts");
    private static final Path TASK_MODELS = Path.of("../shared/corpus/disco-models/task");
    private static final List<String> CETASK = List.of("ABC", "AnnexB", "BChange", "DEF", "Library1", "TailRecursion");

    @TempDir
    Path work;

    /** A console as the command line makes it, printing into {@code out} (scripts' Java output too). */
    private static ConsoleLanguage console(PrintStream out, Path base) {
        return new ConsoleLanguage(out, InteractionOptions.trusted().withScriptOutput(out), base);
    }

    /** Echoes and runs each command as {@code reknit console --commands} does; false after {@code quit}. */
    private static boolean run(ConsoleLanguage console, List<String> lines, PrintStream out) {
        for (String line : lines) {
            out.println(ConsoleLanguage.PROMPT + line);
            if (!console.line(line)) return false;
        }
        return true;
    }

    /** The commands of a transcript script (a leading prompt dropped). */
    private static List<String> commands(String script) {
        List<String> out = new ArrayList<>();
        for (String line : script.replace("\r", "").split("\n")) {
            out.add(line.startsWith(ConsoleLanguage.PROMPT) ? line.substring(ConsoleLanguage.PROMPT.length()) : line);
        }
        return out;
    }

    private interface Body {
        void run(PrintStream out);
    }

    /** What the body prints, with standard output captured (trusted scripts print through java.lang.System.out). */
    private static String captured(Body body) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream capture = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        PrintStream saved = System.out;
        System.setOut(capture);
        try {
            body.run(capture);
        } finally {
            System.setOut(saved);
        }
        return bytes.toString(StandardCharsets.UTF_8);
    }

    private static String whole(List<String> commands, Path base) {
        return captured(out -> {
            ConsoleLanguage c = console(out, base);
            try {
                run(c, commands, out);
            } finally {
                c.close();
            }
        });
    }

    /** Checks every turn of a dialogue; returns how many turns were checked. */
    static int check(String name, List<String> commands, Path base) {
        String expected = whole(commands, base);
        int checked = 0;
        for (int k = 0; k <= commands.size(); k++) {
            List<String> before = commands.subList(0, k), after = commands.subList(k, commands.size());
            String[] json = new String[1];
            boolean[] goesOn = new boolean[1];
            String first = captured(out -> {
                ConsoleLanguage c = console(out, base);
                try {
                    goesOn[0] = run(c, before, out);
                    if (goesOn[0]) json[0] = c.snapshot().toJson();
                } finally {
                    c.close();
                }
            });
            if (!goesOn[0]) break;
            InteractionSnapshot snapshot = InteractionSnapshot.parse(name + "@" + k, json[0]);
            String rest = captured(out -> {
                ConsoleLanguage c = console(out, base);
                try {
                    c.restore(snapshot);
                    run(c, after, out);
                } finally {
                    c.close();
                }
            });
            assertEquals(expected, first + rest, name + ": the transcript after a restore at turn " + k);
            checked++;
        }
        return checked;
    }

    @Test
    void theErrandDialogueAnswersAlikeAfterARestoreAtEveryTurn() throws IOException {
        List<String> commands = commands(Files.readString(Path.of("models/errand.console"), StandardCharsets.UTF_8));
        assertTrue(check("models/errand.console", commands, Path.of("").toAbsolutePath()) >= 10, "every turn of the errand");
    }

    @TestFactory
    Stream<DynamicTest> cetaskTranscriptsAnswerAlikeAfterARestoreAtEveryTurn() {
        assumeTrue(Files.isDirectory(TRANSCRIPTS) && Files.isDirectory(TASK_MODELS),
                "skipped: the CETask transcripts are not beside the repository (../shared/corpus)");
        return CETASK.stream().map(name -> DynamicTest.dynamicTest(name, () -> {
            Path base = Files.createDirectories(work.resolve(name));
            Path models = Files.createDirectories(base.resolve("models"));
            try (Stream<Path> files = Files.list(TASK_MODELS)) {
                for (Path f : (Iterable<Path>) files::iterator) Files.copy(f, models.resolve(f.getFileName()));
            }
            List<String> commands = commands(Files.readString(TRANSCRIPTS.resolve(name), StandardCharsets.UTF_8));
            assertTrue(check(name, commands, base) > 1, name);
        }));
    }

    @Test
    void anotherJvmGoesOnWithTheSameLines() throws Exception {
        List<String> commands = commands(Files.readString(Path.of("models/errand.console"), StandardCharsets.UTF_8));
        Path base = Path.of("").toAbsolutePath();
        String expected = whole(commands, base);
        int k = 4; // after the repair, the user's unlock proposed
        Path file = work.resolve("errand.dialogue.json");
        String first = captured(out -> {
            ConsoleLanguage c = console(out, base);
            try {
                run(c, commands.subList(0, k), out);
                c.snapshot().write(file);
            } finally {
                c.close();
            }
        });
        Path rest = work.resolve("rest.console");
        List<String> lines = new ArrayList<>();
        lines.add("resume " + file);
        lines.addAll(commands.subList(k, commands.size()));
        Files.write(rest, lines, StandardCharsets.UTF_8);
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"),
                "-Dpolyglot.engine.WarnInterpreterOnly=false", Main.class.getName(), "console", "--trust-scripts",
                "--commands", rest.toString()).redirectError(ProcessBuilder.Redirect.INHERIT).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(240, TimeUnit.SECONDS), "the second JVM ended");
        assertEquals(0, p.exitValue(), out);
        String marker = "    # Resumed the dialogue of " + file + "\n";
        assertTrue(out.contains(marker), out);
        assertEquals(expected, first + out.substring(out.indexOf(marker) + marker.length()));
    }
}
