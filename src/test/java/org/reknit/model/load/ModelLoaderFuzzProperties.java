package org.reknit.model.load;

import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.CharRange;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.StringLength;
import org.reknit.model.Diagnostic;

/** A damaged model never makes the loader throw: it always answers with located diagnostics. */
class ModelLoaderFuzzProperties {
    private static final String DOOR = read();

    private static String read() {
        try {
            return Files.readString(Path.of("src/test/resources/valid-models/door.xml"));
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
    }

    @Property(tries = 300)
    void damagedModelsGiveDiagnosticsNotExceptions(@ForAll @IntRange(min = 0, max = 100_000) int where,
                                                   @ForAll @IntRange(min = 0, max = 40) int cut,
                                                   @ForAll @StringLength(max = 6) @CharRange(from = ' ', to = '~') String insert) {
        int at = where % DOOR.length();
        int end = Math.min(DOOR.length(), at + cut);
        String damaged = DOOR.substring(0, at) + insert + DOOR.substring(end);
        LoadResult r = new ModelLoader().loadString("damaged.xml", damaged);
        assertNotNull(r.modelSet());
        for (Diagnostic d : r.diagnostics()) {
            assertTrue(d.location().file().equals("damaged.xml"), d.toString());
            assertTrue(!d.message().isBlank(), d.toString());
        }
    }
}
