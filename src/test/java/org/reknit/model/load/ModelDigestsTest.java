package org.reknit.model.load;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The digests a snapshot names its models by: SHA-256 of the text and the companion properties, worked out when asked. */
class ModelDigestsTest {
    private static String sha256(String text) throws Exception {
        return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(text.getBytes(StandardCharsets.UTF_8)));
    }

    @Test
    void aDigestIsTheSha256OfTheTextAsLoaded() throws Exception {
        String xml = Files.readString(Path.of("models/door.xml"));
        LoadResult loaded = new ModelLoader().loadString("door.xml", xml);
        assertEquals(Map.of("door.xml", sha256(xml)), loaded.digests());
        assertThrows(UnsupportedOperationException.class, () -> loaded.digests().put("door.xml", "0"));
    }

    @Test
    void theCompanionPropertiesCountAndTheOrderIsTheLoadOrder(@TempDir Path dir) throws Exception {
        String xml = Files.readString(Path.of("models/door.xml"));
        Path a = Files.writeString(dir.resolve("a.xml"), xml);
        Path b = Files.writeString(dir.resolve("b.xml"), xml);
        Map<String, String> plain = new ModelLoader().load(List.of(b, a)).digests();
        assertEquals(List.of(b.toString(), a.toString()), List.copyOf(plain.keySet()));
        assertEquals(sha256(xml), plain.get(a.toString()));
        Files.writeString(dir.resolve("a.properties"), "Open@word = open\n");
        Map<String, String> withProperties = new ModelLoader().load(List.of(b, a)).digests();
        assertNotEquals(plain.get(a.toString()), withProperties.get(a.toString()), "the properties change the meaning");
        assertEquals(plain.get(b.toString()), withProperties.get(b.toString()));
    }
}
