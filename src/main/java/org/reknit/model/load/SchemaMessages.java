package org.reknit.model.load;

/** Schema validator messages without validator codes or namespace URIs, prefixed so users know the source. */
final class SchemaMessages {
    private SchemaMessages() {
    }

    static String plain(String raw, boolean standardNamespace) {
        String m = XmlMessages.clean(raw);
        m = m.replace("\"" + Namespaces.CEA_2018 + "\":", "").replace("\"" + Namespaces.CEA_2018_EXT + "\":", "");
        m = m.replace("'{", "{").replace("}'", "}");
        return "schema: " + m + (standardNamespace ? extensionHint(m) : "");
    }

    /** Disco models often use extension features under the standard namespace; say which namespace allows them. */
    private static String extensionHint(String m) {
        boolean inTask = m.contains("One of {") && (m.contains("input") || m.contains("precondition") || m.contains("subtasks, script"));
        if (m.contains("starting with element {binding}") && inTask) {
            return " (a <binding> directly inside <task> needs Disco's extension namespace " + Namespaces.CEA_2018_EXT + ")";
        }
        if (m.contains("Attribute 'type' must appear on element")) {
            return " (Disco's extension namespace " + Namespaces.CEA_2018_EXT + " makes the slot type optional)";
        }
        if (m.contains("Attribute 'task' must appear on element 'step'")) {
            return " (Disco's extension namespace " + Namespaces.CEA_2018_EXT + " makes the step task optional)";
        }
        return "";
    }
}
