package org.reknit.model.load;

import java.util.Set;

/** The XML namespaces a model may use. */
final class Namespaces {
    static final String CEA_2018 = "http://ce.org/cea-2018";
    static final String CEA_2018_EXT = "http://www.cs.wpi.edu/~rich/cetask/cea-2018-ext";
    static final String SYMBOLIC = "urn:reknit:symbolic:1";
    static final Set<String> DUBLIN_CORE = Set.of(
            "http://purl.org/dc/elements/1.1", "http://purl.org/dc/elements/1.1/",
            "http://purl.org/dc/terms", "http://purl.org/dc/terms/");
    static final Set<String> TASK_MODEL = Set.of(CEA_2018, CEA_2018_EXT);

    private Namespaces() {
    }
}
