package org.reknit.cli;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.PrintWriter;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.reknit.model.Diagnostic;

/**
 * Prints diagnostics as text lines ("file:line:col: error: message") or as a JSON array. A problem with a
 * whole file (it is missing, unreadable, too big) has no line: it is said as "reknit: file: message".
 */
public final class DiagnosticPrinter {
    private DiagnosticPrinter() {
    }

    public static void printText(List<Diagnostic> diagnostics, PrintWriter out) {
        for (Diagnostic d : diagnostics) out.println(text(d));
    }

    static String text(Diagnostic d) {
        if (d.location().line() != 0) return d.toString();
        return "reknit: " + d.location().file() + ": " + (d.isError() ? "" : d.severity().label() + ": ") + d.message();
    }

    public static void printJson(List<Diagnostic> diagnostics, PrintWriter out) {
        out.println(Json.write(diagnostics.stream().map(DiagnosticPrinter::row).toList()));
    }

    /** Jackson only for --json: in a class of its own, text output never loads its few hundred classes. */
    private static final class Json {
        private static final ObjectMapper MAPPER = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

        static String write(List<Map<String, Object>> rows) {
            try {
                return MAPPER.writeValueAsString(rows);
            } catch (JsonProcessingException e) {
                throw new IllegalStateException("cannot write diagnostics as JSON", e);
            }
        }
    }

    static Map<String, Object> row(Diagnostic d) {
        Map<String, Object> row = new LinkedHashMap<>();
        row.put("file", d.location().file());
        row.put("line", d.location().line());
        row.put("column", d.location().column());
        row.put("severity", d.severity().label());
        row.put("message", d.message());
        return row;
    }
}
