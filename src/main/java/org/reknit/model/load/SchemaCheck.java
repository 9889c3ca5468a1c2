package org.reknit.model.load;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import javax.xml.XMLConstants;
import javax.xml.parsers.ParserConfigurationException;
import javax.xml.parsers.SAXParserFactory;
import javax.xml.transform.Source;
import javax.xml.transform.sax.SAXSource;
import javax.xml.transform.stream.StreamSource;
import javax.xml.validation.Schema;
import javax.xml.validation.SchemaFactory;
import javax.xml.validation.Validator;
import org.reknit.model.SourceLocation;
import org.xml.sax.ErrorHandler;
import org.xml.sax.InputSource;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;
import org.xml.sax.XMLReader;

/**
 * Checks a document against Reknit's XML Schemas for the standard and the extension namespace, reporting
 * every violation (the validator is told to go on after each).
 */
final class SchemaCheck {
    private static final String[] RESOURCES = {"/org/reknit/model/cea-2018.xsd", "/org/reknit/model/cea-2018-ext.xsd"};
    private static final Schema SCHEMA = compile();

    private SchemaCheck() {
    }

    static void check(String file, byte[] content, String namespace, Diagnostics diagnostics) {
        Validator validator = SCHEMA.newValidator();
        try {
            validator.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            validator.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
            validator.setErrorHandler(new Collector(file, Namespaces.CEA_2018.equals(namespace), diagnostics));
            validator.validate(secureSource(content, file));
        } catch (SAXParseException e) {
            // already reported through the handler; the validator stops at fatal errors
        } catch (SAXException | IOException | ParserConfigurationException | RuntimeException e) {
            diagnostics.error(new SourceLocation(file, 0, 0), "the schema check could not run: " + XmlMessages.clean(e.getMessage()));
        }
    }

    private static Source secureSource(byte[] content, String file) throws SAXException, ParserConfigurationException {
        SAXParserFactory f = SAXParserFactory.newInstance();
        f.setNamespaceAware(true);
        f.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
        f.setFeature("http://xml.org/sax/features/external-general-entities", false);
        f.setFeature("http://xml.org/sax/features/external-parameter-entities", false);
        XMLReader reader = f.newSAXParser().getXMLReader();
        InputSource in = new InputSource(new ByteArrayInputStream(content));
        in.setSystemId(file);
        return new SAXSource(reader, in);
    }

    private static Schema compile() {
        try {
            SchemaFactory f = SchemaFactory.newInstance(XMLConstants.W3C_XML_SCHEMA_NS_URI);
            f.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            f.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
            Source[] sources = new Source[RESOURCES.length];
            for (int i = 0; i < RESOURCES.length; i++) {
                InputStream in = SchemaCheck.class.getResourceAsStream(RESOURCES[i]);
                if (in == null) throw new IllegalStateException("missing schema resource " + RESOURCES[i]);
                sources[i] = new StreamSource(in, RESOURCES[i]);
            }
            return f.newSchema(sources);
        } catch (SAXException e) {
            throw new IllegalStateException("Reknit's own schema does not compile: " + e.getMessage(), e);
        }
    }

    private record Collector(String file, boolean standard, Diagnostics diagnostics) implements ErrorHandler {
        @Override
        public void warning(SAXParseException e) {
            diagnostics.warning(at(e), SchemaMessages.plain(e.getMessage(), standard));
        }

        @Override
        public void error(SAXParseException e) {
            diagnostics.error(at(e), SchemaMessages.plain(e.getMessage(), standard));
        }

        @Override
        public void fatalError(SAXParseException e) throws SAXParseException {
            diagnostics.error(at(e), "the file is not well-formed XML: " + XmlMessages.clean(e.getMessage()));
            throw e;
        }

        private SourceLocation at(SAXParseException e) {
            return new SourceLocation(file, Math.max(e.getLineNumber(), 0), Math.max(e.getColumnNumber(), 0));
        }
    }

}
