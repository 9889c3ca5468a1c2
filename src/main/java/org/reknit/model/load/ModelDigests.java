package org.reknit.model.load;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.AbstractMap;
import java.util.Collections;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;

/**
 * Each loaded document's name to the SHA-256 (hex) of its text and companion properties, worked out the first
 * time anyone looks: only snapshots need them, and the first SHA-256 of a JVM costs 12-17 ms of CPU (the Java
 * security providers start), which every run would otherwise pay at load.
 */
final class ModelDigests extends AbstractMap<String, String> {
    /** A document as loaded: its name, its text and its companion properties. */
    record Document(String name, String text, Map<String, String> properties) {
    }

    private List<Document> documents;
    private volatile Map<String, String> digests;

    ModelDigests(List<Document> documents) {
        this.documents = List.copyOf(documents);
    }

    @Override
    public Set<Entry<String, String>> entrySet() {
        return digests().entrySet();
    }

    private Map<String, String> digests() {
        Map<String, String> known = digests;
        if (known != null) return known;
        synchronized (this) {
            if (digests == null) {
                Map<String, String> worked = new LinkedHashMap<>();
                for (Document d : documents) worked.put(d.name(), digest(d));
                digests = Collections.unmodifiableMap(worked);
                documents = null; // the texts are no longer needed
            }
            return digests;
        }
    }

    /** SHA-256 of the text as loaded and of its companion properties (both change what the model means). */
    private static String digest(Document d) {
        try {
            MessageDigest sha = MessageDigest.getInstance("SHA-256");
            sha.update(d.text().getBytes(StandardCharsets.UTF_8));
            new TreeMap<>(d.properties()).forEach((k, v) -> sha.update(("\n" + k + "=" + v).getBytes(StandardCharsets.UTF_8)));
            return HexFormat.of().formatHex(sha.digest());
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java has SHA-256", e);
        }
    }
}
