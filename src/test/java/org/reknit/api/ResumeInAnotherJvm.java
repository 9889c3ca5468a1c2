package org.reknit.api;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.reknit.model.load.ModelLoader;

/** Run by SnapshotAcrossJvmsTest in a second JVM: restores a snapshot file and prints the report without its times. */
public final class ResumeInAnotherJvm {
    private ResumeInAnotherJvm() { }

    public static void main(String[] args) {
        List<Path> models = new ArrayList<>();
        for (int i = 1; i < args.length; i++) models.add(Path.of(args[i]));
        try (Session s = Session.restore(new ModelLoader().load(models), SessionSnapshot.read(Path.of(args[0])),
                RunOptions.defaults())) {
            System.out.println(SnapshotReplay.comparable(s.run()));
        }
    }
}
