package org.reknit.model.load;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.AbstractMap;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The digests a snapshot names its models by, hashed when asked for: the same values, however they are read. */
class DocumentDigestsTest {
    private static final String MODEL = "<taskModel about=\"urn:test:d\" xmlns=\"http://ce.org/cea-2018\"><task id=\"Ä\"/></taskModel>";
    private static final String OTHER = MODEL.replace("urn:test:d", "urn:test:e");

    @Test
    void eachDocumentIsNamedByTheSha256OfItsUtf8Text() throws Exception {
        LoadResult r = new ModelLoader().loadStrings(List.of(new AbstractMap.SimpleEntry<>("a.xml", MODEL),
                new AbstractMap.SimpleEntry<>("b.xml", OTHER)));
        assertEquals(sha256(MODEL), r.digests().get("a.xml"));
        assertEquals(sha256(OTHER), r.digests().get("b.xml"));
        assertNull(r.digests().get("c.xml"));
        assertEquals(List.of("a.xml", "b.xml"), List.copyOf(r.digests().keySet()));
        assertEquals(Map.of("a.xml", sha256(MODEL), "b.xml", sha256(OTHER)), r.digests());
        assertEquals(r.digests(), new LoadResult(r.models(), r.diagnostics(), r.modelSet(), r.digests()).digests());
    }

    @Test
    void companionPropertiesChangeTheDigest(@TempDir Path dir) throws Exception {
        Path model = Files.writeString(dir.resolve("m.xml"), MODEL);
        String bare = new ModelLoader().load(model).digests().get(model.toString());
        assertEquals(sha256(MODEL), bare);
        Files.writeString(dir.resolve("m.properties"), "b=2\na=1\n");
        String withProperties = new ModelLoader().load(model).digests().get(model.toString());
        assertEquals(sha256(MODEL + "\na=1\nb=2"), withProperties);
        assertFalse(bare.equals(withProperties));
    }

    private static String sha256(String text) throws Exception {
        return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(text.getBytes(StandardCharsets.UTF_8)));
    }
}
