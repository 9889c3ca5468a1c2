package org.reknit.model.load;

/** Schema validator messages without validator codes or namespace URIs, prefixed so users know the source. */
final class SchemaMessages {
    private SchemaMessages() {
    }

    static String plain(String raw) {
        String m = XmlMessages.clean(raw);
        m = m.replace("\"" + Namespaces.CEA_2018 + "\":", "").replace("\"" + Namespaces.CEA_2018_EXT + "\":", "");
        m = m.replace("'{", "{").replace("}'", "}");
        return "schema: " + m;
    }
}
