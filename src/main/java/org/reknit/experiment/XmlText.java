package org.reknit.experiment;

/** Text and attribute values for the XML the experiment writes (models, SVG figures). */
final class XmlText {
    private XmlText() { }

    static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }
}
