package org.reknit.model.load;

import java.util.ArrayList;
import java.util.List;

import org.reknit.model.TaskModel;

/**
 * One model file a snapshot belongs to, named by the SHA-256 of its text (and companion properties), so that
 * a snapshot is refused on models that changed, wherever the files moved.
 *
 * @param file   its name when the snapshot was taken
 * @param sha256 the SHA-256 (hex) of its text and companion properties ({@link LoadResult#digests()})
 */
public record ModelDigest(String file, String sha256) {
    /**
     * The digests of loaded models, in load order.
     *
     * @param models models read by {@link ModelLoader}
     * @return one digest per model
     * @throws IllegalArgumentException naming a model that was not read from a file (it has no digest)
     */
    public static List<ModelDigest> of(LoadResult models) {
        List<ModelDigest> out = new ArrayList<>();
        for (TaskModel m : models.models()) {
            String sha = models.digests().get(m.file());
            if (sha == null) {
                throw new IllegalArgumentException(m.file() + ": the model was not read by ModelLoader, so a snapshot cannot name it by its digest");
            }
            out.add(new ModelDigest(m.file(), sha));
        }
        return out;
    }

    /**
     * Why loaded models are not those a snapshot belongs to (the same number, each with the same digest), or null.
     *
     * @param models the models loaded now
     * @param then   the snapshot's digests
     * @return the reason, naming the file, or null when they are the same
     */
    public static String mismatch(LoadResult models, List<ModelDigest> then) {
        List<TaskModel> loaded = models.models();
        if (loaded.size() != then.size()) {
            return "the snapshot belongs to " + then.size() + " model file(s) ("
                    + String.join(", ", then.stream().map(ModelDigest::file).toList()) + "); " + loaded.size() + " were loaded";
        }
        for (int i = 0; i < then.size(); i++) {
            String now = models.digests().get(loaded.get(i).file());
            if (now == null || !now.equals(then.get(i).sha256())) {
                return loaded.get(i).file() + ": the model is not the one the snapshot belongs to (" + then.get(i).file()
                        + ", SHA-256 " + abbreviated(then.get(i).sha256()) + "; now " + (now == null ? "unknown" : abbreviated(now))
                        + "): a session resumes only on the models it ran";
            }
        }
        return null;
    }

    private static String abbreviated(String sha) {
        return sha == null ? "none" : sha.length() > 12 ? sha.substring(0, 12) + "..." : sha;
    }
}
