package org.reknit.model.load;

import java.util.ArrayList;
import java.util.List;
import javax.xml.stream.Location;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamReader;
import javax.xml.validation.ValidatorHandler;
import org.reknit.model.SourceLocation;
import org.xml.sax.ErrorHandler;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;
import org.xml.sax.helpers.AttributesImpl;

/**
 * Hands the events the document reader pulls to a schema {@link ValidatorHandler}, so that checking the
 * schema costs no second parse of the document. Violations are held back until {@link #reportTo}: a
 * document the reader gives up on gets no schema check at all, as when the check was a pass of its own.
 */
final class SchemaFeed {
    private final String file;
    private final ValidatorHandler validator;
    private final List<Violation> violations = new ArrayList<>();
    private final AttributesImpl attributes = new AttributesImpl();
    private XMLStreamReader reader;
    private String failure;
    private boolean stopped;
    private int depth;

    SchemaFeed(String file, ValidatorHandler validator) {
        this.file = file;
        this.validator = validator;
        validator.setErrorHandler(new Collector());
    }

    /** Passes on the event the reader has just moved to. */
    void event(XMLStreamReader r, int type) {
        if (stopped) return;
        try {
            if (reader == null) start(r);
            switch (type) {
                case XMLStreamConstants.START_ELEMENT -> startElement();
                case XMLStreamConstants.END_ELEMENT -> endElement();
                case XMLStreamConstants.CHARACTERS, XMLStreamConstants.CDATA, XMLStreamConstants.SPACE -> {
                    if (depth > 0) validator.characters(r.getTextCharacters(), r.getTextStart(), r.getTextLength());
                }
                case XMLStreamConstants.END_DOCUMENT -> validator.endDocument();
                default -> { }
            }
        } catch (SAXParseException e) {
            stopped = true; // already reported through the handler; the validator stops at fatal errors
        } catch (SAXException | RuntimeException e) {
            stopped = true;
            failure = "the schema check could not run: " + XmlMessages.clean(e.getMessage());
        }
    }

    /** Gives up before the first event: the check cannot run. */
    void stop(String why) {
        stopped = true;
        failure = why;
    }

    /** Reports the violations found, worded for the namespace of the document's root. */
    void reportTo(Diagnostics diagnostics, String namespace) {
        boolean standard = Namespaces.CEA_2018.equals(namespace);
        for (Violation v : violations) {
            switch (v.kind) {
                case WARNING -> diagnostics.warning(v.at, SchemaMessages.plain(v.e.getMessage(), standard));
                case ERROR -> diagnostics.error(v.at, SchemaMessages.plain(v.e.getMessage(), standard));
                case FATAL -> diagnostics.error(v.at, "the file is not well-formed XML: " + XmlMessages.clean(v.e.getMessage()));
            }
        }
        if (failure != null) diagnostics.error(new SourceLocation(file, 0, 0), failure);
    }

    private void start(XMLStreamReader r) throws SAXException {
        reader = r;
        validator.setDocumentLocator(new ReaderLocator());
        validator.startDocument();
    }

    private void startElement() throws SAXException {
        for (int i = 0; i < reader.getNamespaceCount(); i++) {
            validator.startPrefixMapping(orEmpty(reader.getNamespacePrefix(i)), orEmpty(reader.getNamespaceURI(i)));
        }
        attributes.clear();
        for (int i = 0; i < reader.getAttributeCount(); i++) {
            String local = reader.getAttributeLocalName(i);
            attributes.addAttribute(orEmpty(reader.getAttributeNamespace(i)), local,
                    qualified(reader.getAttributePrefix(i), local), orEmpty(reader.getAttributeType(i)), reader.getAttributeValue(i));
        }
        String local = reader.getLocalName();
        validator.startElement(orEmpty(reader.getNamespaceURI()), local, qualified(reader.getPrefix(), local), attributes);
        depth++;
    }

    private void endElement() throws SAXException {
        String local = reader.getLocalName();
        validator.endElement(orEmpty(reader.getNamespaceURI()), local, qualified(reader.getPrefix(), local));
        for (int i = 0; i < reader.getNamespaceCount(); i++) validator.endPrefixMapping(orEmpty(reader.getNamespacePrefix(i)));
        depth--;
    }

    private static String qualified(String prefix, String local) {
        return prefix == null || prefix.isEmpty() ? local : prefix + ":" + local;
    }

    private static String orEmpty(String s) {
        return s == null ? "" : s;
    }

    private enum Kind { WARNING, ERROR, FATAL }

    private record Violation(Kind kind, SAXParseException e, SourceLocation at) {
    }

    private final class Collector implements ErrorHandler {
        @Override
        public void warning(SAXParseException e) {
            violations.add(new Violation(Kind.WARNING, e, at(e)));
        }

        @Override
        public void error(SAXParseException e) {
            violations.add(new Violation(Kind.ERROR, e, at(e)));
        }

        @Override
        public void fatalError(SAXParseException e) throws SAXParseException {
            violations.add(new Violation(Kind.FATAL, e, at(e)));
            throw e;
        }

        private SourceLocation at(SAXParseException e) {
            return new SourceLocation(file, Math.max(e.getLineNumber(), 0), Math.max(e.getColumnNumber(), 0));
        }
    }

    /** Positions as the reader sees them: the same scanner positions a SAX parse of the document reports. */
    private final class ReaderLocator implements Locator {
        @Override
        public String getPublicId() {
            return null;
        }

        @Override
        public String getSystemId() {
            return file;
        }

        @Override
        public int getLineNumber() {
            Location l = reader.getLocation();
            return l == null ? -1 : l.getLineNumber();
        }

        @Override
        public int getColumnNumber() {
            Location l = reader.getLocation();
            return l == null ? -1 : l.getColumnNumber();
        }
    }
}
