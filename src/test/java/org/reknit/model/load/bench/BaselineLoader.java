package org.reknit.model.load.bench;

import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/**
 * The model loader of another build (its {@code target/classes}), in a class loader of its own so that its
 * classes do not mix with this build's. Results come back as text, the one form both builds share.
 */
final class BaselineLoader {
    private final Class<?> loaderClass;
    private final Method loadString;
    private final Method loadStrings;
    private final Method ok;
    private final Method models;
    private final Method diagnostics;

    BaselineLoader(Path classes) throws Exception {
        URL[] urls = {classes.toUri().toURL()};
        ClassLoader cl = new URLClassLoader(urls, BaselineLoader.class.getClassLoader().getParent());
        loaderClass = cl.loadClass("org.reknit.model.load.ModelLoader");
        loadString = loaderClass.getMethod("loadString", String.class, String.class);
        loadStrings = loaderClass.getMethod("loadStrings", List.class);
        Class<?> result = cl.loadClass("org.reknit.model.load.LoadResult");
        ok = result.getMethod("ok");
        models = result.getMethod("models");
        diagnostics = result.getMethod("diagnostics");
    }

    boolean loadsWithoutErrors(String name, String xml) throws Exception {
        return (Boolean) ok.invoke(loadString.invoke(loaderClass.getConstructor().newInstance(), name, xml));
    }

    /** The models and diagnostics loading gave, as text. */
    String describe(List<Map.Entry<String, String>> documents) throws Exception {
        Object r = loadStrings.invoke(loaderClass.getConstructor().newInstance(), documents);
        return models.invoke(r) + "\n" + diagnostics.invoke(r);
    }
}
