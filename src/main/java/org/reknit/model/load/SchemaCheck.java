package org.reknit.model.load;

final class SchemaCheck {
    static void check(String file, byte[] content, Diagnostics diagnostics) { }
}
