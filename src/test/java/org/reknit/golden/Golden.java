package org.reknit.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Pattern;

/**
 * Golden files under {@code src/test/resources/golden}: the expected output of a whole run, after the
 * parts that vary between runs (timings) are normalised. Run the tests with {@code -Dgolden.update=true}
 * to write the current output as the new goldens instead of comparing (then review the diff in git).
 */
final class Golden {
    static final Path DIR = Path.of("src", "test", "resources", "golden");
    private static final boolean UPDATE = Boolean.getBoolean("golden.update");

    /** {@code (48922 us)} in the trace, the microseconds in {@code [3 states, 370162 us]}. */
    private static final Pattern TEXT_MICROS = Pattern.compile("\\b\\d+ us\\b");
    /** Any JSON field whose name ends in {@code micros} / {@code Micros}. */
    private static final Pattern JSON_MICROS = Pattern.compile("(\"\\w*[mM]icros\"\\s*:\\s*)\\d+");

    private Golden() { }

    static String normaliseText(String s) {
        return TEXT_MICROS.matcher(unix(s)).replaceAll("N us");
    }

    static String normaliseJson(String s) {
        return JSON_MICROS.matcher(unix(s)).replaceAll("$10");
    }

    private static String unix(String s) {
        return s.replace("\r\n", "\n");
    }

    /** Compares {@code actual} (already normalised) with the golden file, or rewrites it in update mode. */
    static void check(String fileName, String actual) {
        Path file = DIR.resolve(fileName);
        try {
            if (UPDATE) {
                Files.createDirectories(DIR);
                Files.writeString(file, actual, StandardCharsets.UTF_8);
                return;
            }
            assertTrue(Files.exists(file), () -> "no golden file " + file + "; run with -Dgolden.update=true to create it");
            assertEquals(Files.readString(file, StandardCharsets.UTF_8), actual,
                    () -> "output differs from " + file + " (if the change is intended, regenerate with -Dgolden.update=true)");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
