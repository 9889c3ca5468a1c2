package org.reknit.model.load;

import java.io.IOException;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.AbstractMap;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Properties;
import org.reknit.model.ModelSet;
import org.reknit.model.SourceLocation;
import org.reknit.model.TaskModel;

/**
 * Loads CEA-2018 task models (standard or Disco extension namespace, with the optional symbolic layer)
 * as one {@link ModelSet}: reads each file, checks it against the schema, resolves references across
 * the files and checks their meaning. Every problem found is reported, each with file, line and column.
 * JavaScript syntax is not checked here (the model layer has no script engine).
 */
public final class ModelLoader {
    private final LoaderLimits limits;

    public ModelLoader() {
        this(LoaderLimits.DEFAULT);
    }

    public ModelLoader(LoaderLimits limits) {
        this.limits = limits;
    }

    /** Loads the files in order; a {@code Foo.properties} beside {@code Foo.xml} is read as its companion. */
    public LoadResult load(List<Path> files) {
        List<Source> sources = new ArrayList<>();
        Diagnostics diagnostics = new Diagnostics();
        for (Path file : files) {
            String name = file.toString();
            String text = readBounded(file, diagnostics);
            if (text == null) continue;
            sources.add(new Source(name, text, companionProperties(file, diagnostics)));
        }
        return loadSources(sources, diagnostics);
    }

    public LoadResult load(Path... files) {
        return load(List.of(files));
    }

    public LoadResult loadString(String fileName, String xml) {
        return loadStrings(List.of(new AbstractMap.SimpleEntry<>(fileName, xml)));
    }

    /** Loads in-memory documents in order (file name to XML text), as {@link #load} does files. */
    public LoadResult loadStrings(List<Map.Entry<String, String>> documents) {
        Diagnostics diagnostics = new Diagnostics();
        List<Source> sources = new ArrayList<>();
        for (Map.Entry<String, String> d : documents) {
            if (d.getValue().length() > limits.maxFileBytes()) {
                diagnostics.error(new SourceLocation(d.getKey(), 0, 0), "the document is " + d.getValue().length()
                        + " characters long; models larger than " + limits.maxFileBytes() + " are refused (LoaderLimits.maxFileBytes)");
                continue;
            }
            sources.add(new Source(d.getKey(), d.getValue(), Map.of()));
        }
        return loadSources(sources, diagnostics);
    }

    private LoadResult loadSources(List<Source> sources, Diagnostics diagnostics) {
        List<TaskModel> models = new ArrayList<>();
        List<ModelDigests.Document> documents = new ArrayList<>();
        for (Source s : sources) {
            documents.add(new ModelDigests.Document(s.name, s.text, s.properties));
            DocumentReader reader = new DocumentReader(s.name, diagnostics, limits);
            SchemaFeed schema = SchemaCheck.feed(s.name);
            TaskModel model = reader.read(s.text, s.properties, schema);
            if (model == null) continue; // not a task model at all: a schema check would only repeat that
            schema.reportTo(diagnostics, reader.namespace());
            models.add(model);
        }
        List<TaskModel> resolved = TaskRefResolver.resolve(models, diagnostics);
        new MeaningCheck(resolved, diagnostics).run();
        List<org.reknit.model.Diagnostic> sorted = DiagnosticOrder.sort(diagnostics.all(), sources.stream().map(s -> s.name).toList());
        return new LoadResult(resolved, sorted, new ModelSet(resolved), new ModelDigests(documents));
    }

    /** The file's text, or null when it cannot be read (the reason is reported). */
    private String readBounded(Path file, Diagnostics diagnostics) {
        SourceLocation at = new SourceLocation(file.toString(), 0, 0);
        try {
            return XmlDecoding.decode(BoundedFile.read(file, limits.maxFileBytes(), "model", "LoaderLimits.maxFileBytes"), file.toString());
        } catch (BoundedFile.Refused e) {
            diagnostics.error(at, e.getMessage());
        } catch (FatalModelProblem p) {
            diagnostics.error(p.location(), p.getMessage());
        }
        return null;
    }

    private Map<String, String> companionProperties(Path file, Diagnostics diagnostics) {
        String name = file.getFileName().toString();
        if (!name.endsWith(".xml")) return Map.of();
        Path companion = file.resolveSibling(name.substring(0, name.length() - 4) + ".properties");
        if (!Files.exists(companion)) return Map.of();
        try {
            byte[] bytes = BoundedFile.read(companion, limits.maxFileBytes(), "properties file", "LoaderLimits.maxFileBytes");
            Properties p = new Properties();
            p.load(new StringReader(new String(bytes, StandardCharsets.ISO_8859_1)));
            Map<String, String> out = new LinkedHashMap<>();
            for (String key : p.stringPropertyNames()) out.put(key, p.getProperty(key));
            return out;
        } catch (BoundedFile.Refused e) {
            diagnostics.error(new SourceLocation(companion.toString(), 0, 0), e.getMessage());
            return Map.of();
        } catch (IOException | IllegalArgumentException e) {
            diagnostics.error(new SourceLocation(companion.toString(), 0, 0), "cannot read the properties file: " + e.getMessage());
            return Map.of();
        }
    }

    private record Source(String name, String text, Map<String, String> properties) {
    }
}
