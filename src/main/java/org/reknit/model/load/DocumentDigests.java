package org.reknit.model.load;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.AbstractMap;
import java.util.Collections;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;

/**
 * Each loaded document's name to the SHA-256 (hex) of its text and companion properties, each hashed when it
 * is first asked for. Only snapshots read digests, and hashing every document at every load was the largest
 * cost loading had gained since {@code bce07a5} in a JVM still warming up, where the evaluation loads its
 * models (docs/ARCHITECTURE.md, "Loading, session 6"). Read-only once {@link ModelLoader} hands it out; a
 * document's text is let go once it is hashed.
 */
final class DocumentDigests extends AbstractMap<String, String> {
    private final Map<String, Document> byName = new LinkedHashMap<>();

    /** While loading: the document read under {@code name} (a later one of the same name replaces it). */
    void add(String name, String text, Map<String, String> properties) {
        byName.put(name, new Document(text, properties));
    }

    @Override
    public String get(Object name) {
        Document d = byName.get(name);
        return d == null ? null : d.sha256();
    }

    @Override
    public boolean containsKey(Object name) {
        return byName.containsKey(name);
    }

    @Override
    public int size() {
        return byName.size();
    }

    @Override
    public Set<String> keySet() {
        return Collections.unmodifiableSet(byName.keySet());
    }

    /** Every entry, so every document is hashed. */
    @Override
    public Set<Entry<String, String>> entrySet() {
        Set<Entry<String, String>> entries = new LinkedHashSet<>();
        byName.forEach((name, d) -> entries.add(Map.entry(name, d.sha256())));
        return Collections.unmodifiableSet(entries);
    }

    /** A document until it is hashed, then only its digest (synchronized: a result may be shared by threads). */
    private static final class Document {
        private String text;
        private Map<String, String> properties;
        private String sha256;

        Document(String text, Map<String, String> properties) {
            this.text = text;
            this.properties = properties;
        }

        synchronized String sha256() {
            if (sha256 == null) {
                sha256 = digest(text, properties);
                text = null;
                properties = null;
            }
            return sha256;
        }

        private static String digest(String text, Map<String, String> properties) {
            try {
                MessageDigest sha = MessageDigest.getInstance("SHA-256");
                sha.update(text.getBytes(StandardCharsets.UTF_8));
                new TreeMap<>(properties).forEach((k, v) -> sha.update(("\n" + k + "=" + v).getBytes(StandardCharsets.UTF_8)));
                return HexFormat.of().formatHex(sha.digest());
            } catch (NoSuchAlgorithmException e) {
                throw new IllegalStateException("every Java has SHA-256", e);
            }
        }
    }
}
