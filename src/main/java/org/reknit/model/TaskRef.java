package org.reknit.model;

/**
 * A reference to a task class: the {@code about} URI of the model that defines it and its local id.
 * Resolving a QName written in XML gives one of these.
 */
public record TaskRef(String modelUri, String id) {
    @Override
    public String toString() {
        return id;
    }

    public String qualified() {
        return modelUri + "#" + id;
    }
}
