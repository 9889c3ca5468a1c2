package org.reknit.model.load;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.reknit.model.Diagnostic;
import org.reknit.model.TaskModel;

/** Every model of the Disco corpus loads without errors; a file dropped there is tested automatically. */
class CorpusLoadTest {

    @TestFactory
    Stream<DynamicTest> everyCorpusModelLoadsWithoutErrors() {
        Assumptions.assumeTrue(CorpusModels.present(),
                "skipped: the Disco corpus " + CorpusModels.ROOT + " is not present");
        List<Path> files = CorpusModels.modelFiles();
        assertFalse(files.isEmpty(), "the corpus folder holds no models");
        CorpusModels corpus = new CorpusModels(files);
        ModelLoader loader = new ModelLoader();
        return files.stream().map(file -> DynamicTest.dynamicTest(CorpusModels.ROOT.relativize(file).toString(), () -> {
            List<Path> order = corpus.loadOrderFor(file);
            LoadResult result = loader.load(order);
            List<Diagnostic> errors = result.errors();
            assertTrue(errors.isEmpty(), () -> "loading " + order + " gave:\n" + errors);
            assertEquals(order.size(), result.models().size());
            TaskModel model = result.models().get(result.models().size() - 1);
            assertFalse(model.about().isEmpty(), "the model has no about URI");
        }));
    }

    @Test
    void discoAbbreviationsResolveToTheBuiltInTasks() {
        Assumptions.assumeTrue(CorpusModels.present(), "skipped: the Disco corpus is not present");
        Path disco = CorpusModels.ROOT.resolve("disco/Disco.xml");
        Path test = CorpusModels.ROOT.resolve("disco/Test.xml");
        LoadResult result = new ModelLoader().load(List.of(disco, test));
        assertTrue(result.ok(), () -> result.errors().toString());
        long unresolved = result.models().get(1).tasks().stream()
                .flatMap(t -> t.nestedRecipes().stream())
                .flatMap(r -> r.steps().stream())
                .filter(s -> s.task() != null && s.task().modelUri().equals("urn:disco.wpi.edu:Disco"))
                .filter(s -> result.modelSet().task(s.task()) == null)
                .count();
        assertEquals(0, unresolved, "some disco: step references do not name a built-in task");
    }

    @Test
    void companionPropertiesAreRead() {
        Assumptions.assumeTrue(CorpusModels.present(), "skipped: the Disco corpus is not present");
        LoadResult result = new ModelLoader().load(List.of(CorpusModels.ROOT.resolve("task/ABC.xml"),
                CorpusModels.ROOT.resolve("task/GHIJ.xml")));
        assertTrue(result.ok(), () -> result.errors().toString());
        assertFalse(result.models().get(1).properties().isEmpty(), "GHIJ.properties was not read");
    }
}
