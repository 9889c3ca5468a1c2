package org.reknit.model.load;

/** Makes parser and schema messages read as plain sentences (drops positions and cvc codes). */
final class XmlMessages {
    private XmlMessages() {
    }

    static String clean(String raw) {
        if (raw == null) return "unknown problem";
        String m = raw.strip();
        int msg = m.indexOf("Message: ");
        if (msg >= 0) m = m.substring(msg + "Message: ".length());
        m = m.replaceFirst("^cvc-[A-Za-z0-9.\\-]+:\\s*", "");
        m = m.replaceFirst("^s4s-[A-Za-z0-9.\\-]+:\\s*", "");
        return m.replaceAll("\\s+", " ").strip();
    }
}
