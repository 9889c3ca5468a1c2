package org.reknit.model.load;

import java.io.InputStream;
import javax.xml.XMLConstants;
import javax.xml.transform.Source;
import javax.xml.transform.stream.StreamSource;
import javax.xml.validation.Schema;
import javax.xml.validation.SchemaFactory;
import javax.xml.validation.ValidatorHandler;
import org.xml.sax.SAXException;

/**
 * Checks a document against Reknit's XML Schemas for the standard and the extension namespace, reporting
 * every violation (the validator is told to go on after each). The check runs in the reader's own pass over
 * the document ({@link SchemaFeed}).
 */
final class SchemaCheck {
    private static final String[] RESOURCES = {"/org/reknit/model/cea-2018.xsd", "/org/reknit/model/cea-2018-ext.xsd"};
    private static final Schema SCHEMA = compile();

    private SchemaCheck() {
    }

    /** A check of one document, fed by the events its reader pulls (the schema is compiled once and shared). */
    static SchemaFeed feed(String file) {
        ValidatorHandler validator = SCHEMA.newValidatorHandler();
        SchemaFeed feed = new SchemaFeed(file, validator);
        try {
            validator.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            validator.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
        } catch (SAXException | RuntimeException e) {
            feed.stop("the schema check could not run: " + XmlMessages.clean(e.getMessage()));
        }
        return feed;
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
}
