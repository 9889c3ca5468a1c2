package org.reknit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** When {@code java -jar} starts a second, fast JVM, and with which flags (the timing is scripts/bench-startup's). */
class FastStartTest {
    @Test
    void onlyShortCommandsRunFromAJarAreRelaunched() {
        // The tests run from target/classes, not from a jar: nothing to relaunch.
        assertTrue(FastStart.ownJar().isEmpty());
        assertTrue(FastStart.relaunchCommand(new String[] {"run", "models/door.xml"}).isEmpty());
        assertTrue(FastStart.relaunchCommand(new String[] {"experiment", "--out", "x"}).isEmpty());
        assertTrue(FastStart.relaunchCommand(new String[0]).isEmpty());
    }

    @Test
    void theFlagsAreTheLaunchersAndJava24AllowsTruffleItsUnsafe() {
        List<String> java17 = FastStart.fastFlags(17);
        assertTrue(java17.containsAll(List.of("-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC")), java17.toString());
        assertFalse(java17.stream().anyMatch(f -> f.startsWith("--sun-misc")), "Java 17 does not know the flag");
        List<String> java25 = FastStart.fastFlags(25);
        assertTrue(java25.contains("--sun-misc-unsafe-memory-access=allow"), java25.toString());
        assertFalse(java25.stream().anyMatch(f -> f.startsWith("--enable-native-access")),
                "the manifest allows native access; the flag would turn off the JDK's own archive");
    }

    @Test
    void theArchiveIsNamedForTheJarsBuildAndLivesBesideIt(@TempDir Path dir) throws IOException {
        Path jar = Files.writeString(dir.resolve("reknit-1.0.jar"), "not really a jar");
        Files.setLastModifiedTime(jar, FileTime.fromMillis(1_000_000L));
        Path first = FastStart.archiveFor(jar);
        assertEquals(dir.toAbsolutePath(), first.getParent());
        assertTrue(first.getFileName().toString().startsWith("reknit-1.0-") && first.toString().endsWith(".jsa"), first.toString());
        Files.setLastModifiedTime(jar, FileTime.fromMillis(2_000_000L));
        assertNotEquals(first, FastStart.archiveFor(jar), "a rebuilt jar needs a new archive");
    }

    @Test
    void aNewArchiveDeletesThisJdksArchivesOfEarlierBuildsOnly(@TempDir Path dir) throws IOException {
        Path jar = Files.writeString(dir.resolve("reknit-1.0.jar"), "not really a jar");
        Files.setLastModifiedTime(jar, FileTime.fromMillis(1_000_000L));
        Path old = Files.writeString(FastStart.archiveFor(jar), "old build");
        String jdk = old.getFileName().toString().substring(old.getFileName().toString().lastIndexOf('-'));
        Path otherJdk = Files.writeString(dir.resolve(old.getFileName().toString().replace(jdk, "-0ther.jsa")), "other JDK");
        Path otherJar = Files.writeString(dir.resolve("reknit-2.0-" + "f4240" + jdk), "another jar");
        Files.setLastModifiedTime(jar, FileTime.fromMillis(2_000_000L));
        Path current = Files.writeString(FastStart.archiveFor(jar), "this build");
        FastStart.deleteEarlierBuilds(current);
        assertFalse(Files.exists(old), "the same jar's earlier build, same JDK");
        assertTrue(Files.exists(current) && Files.exists(otherJdk) && Files.exists(otherJar));
    }
}
