package org.reknit.cli;

import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.Set;

/**
 * {@code java -jar reknit.jar run ...} starts the JVM with its default flags, which for a short command cost
 * about three times the launcher's time: C2 compiles Truffle's interpreter, and every class is loaded and
 * verified from the jars. A jar's manifest cannot set JVM flags, so for the short commands the jar starts
 * a second JVM with the launcher's flags (C1 only, the serial collector, a class-data archive of the classes
 * a run loads, made on the first run) and waits for it. {@code REKNIT_RELAUNCH=0} turns this off; the
 * launcher {@code scripts/reknit} already passes the flags and says so with {@code -Dreknit.fast=true}.
 */
final class FastStart {
    /** Commands that end in seconds; long ones (experiment) keep the default JIT. */
    private static final Set<String> SHORT_COMMANDS = Set.of("run", "validate");
    static final String FAST_PROPERTY = "reknit.fast";

    private FastStart() {
    }

    /** The command line of a JVM started with the fast flags, or empty when this JVM should run the command itself. */
    static Optional<List<String>> relaunchCommand(String[] args) {
        if (args.length == 0 || !SHORT_COMMANDS.contains(args[0])) return Optional.empty();
        if (Boolean.getBoolean(FAST_PROPERTY) || "0".equals(System.getenv("REKNIT_RELAUNCH"))) return Optional.empty();
        Optional<Path> jar = ownJar();
        Optional<String> java = ProcessHandle.current().info().command();
        if (jar.isEmpty() || java.isEmpty()) return Optional.empty();
        List<String> command = new ArrayList<>();
        command.add(java.get());
        command.addAll(userJvmOptions());
        command.addAll(fastFlags(Runtime.version().feature()));
        command.add("-D" + FAST_PROPERTY + "=true");
        command.add("-jar");
        command.add(jar.get().toString());
        command.addAll(Arrays.asList(args));
        return Optional.of(command);
    }

    /**
     * The flags of {@code scripts/reknit} for a JDK of this feature version. Java 24+ warns on every run that
     * Truffle uses {@code sun.misc.Unsafe} unless it is allowed; its native library is allowed by the
     * manifest's {@code Enable-Native-Access} (the flag would also turn off the JDK's own class-data archive).
     */
    static List<String> fastFlags(int javaFeature) {
        List<String> flags = new ArrayList<>(List.of("-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC",
                "-Xshare:auto", "-Xlog:disable", "-Xlog:all=warning:stderr"));
        if (javaFeature >= 24) flags.add("--sun-misc-unsafe-memory-access=allow");
        return flags;
    }

    /**
     * Runs the command in a fast JVM and returns its exit code; the class-data archive is used when it is
     * there, and written by this run when it is not (into a temporary file renamed once it is complete, so
     * two first runs at once cannot leave a torn archive). Empty when the JVM could not be started.
     */
    static Optional<Integer> relaunch(List<String> command, Path archive) {
        List<String> cmd = new ArrayList<>(command);
        int jvmOptionsEnd = cmd.indexOf("-jar");
        Path partial = null;
        if (archive != null) {
            if (Files.isRegularFile(archive)) {
                cmd.add(jvmOptionsEnd, "-XX:SharedArchiveFile=" + archive);
            } else {
                partial = archive.resolveSibling(archive.getFileName() + "." + ProcessHandle.current().pid() + ".tmp");
                cmd.add(jvmOptionsEnd, "-XX:ArchiveClassesAtExit=" + partial);
                cmd.remove("-Xlog:all=warning:stderr"); // dumping lists every class it skips: not the user's business
            }
        }
        try {
            Process child = new ProcessBuilder(cmd).inheritIO().start();
            // If this JVM is told to stop (SIGTERM, a timeout), the run it started stops with it.
            Thread stopChild = new Thread(child::destroy);
            Runtime.getRuntime().addShutdownHook(stopChild);
            int code = child.waitFor();
            Runtime.getRuntime().removeShutdownHook(stopChild);
            if (partial != null && Files.isRegularFile(partial)) {
                Files.move(partial, archive, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
                deleteEarlierBuilds(archive);
            }
            return Optional.of(code);
        } catch (IOException e) {
            return Optional.empty();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return Optional.of(ExitCodes.INTERNAL_ERROR);
        } finally {
            if (partial != null) partial.toFile().delete();
        }
    }

    /**
     * Where this jar's class-data archive goes: beside the jar if that folder is writable, else in the user's
     * cache. The name carries the jar's time stamp and the JDK, since an archive only fits the exact jar and JVM.
     */
    static Path archiveFor(Path jar) {
        try {
            String stamp = Long.toHexString(Files.getLastModifiedTime(jar).toMillis());
            String jdk = Integer.toHexString((System.getProperty("java.home") + Runtime.version()).hashCode());
            String name = jar.getFileName().toString().replaceFirst("\\.jar$", "") + "-" + stamp + "-" + jdk + ".jsa";
            Path dir = jar.toAbsolutePath().getParent();
            if (dir != null && Files.isWritable(dir)) return dir.resolve(name);
            String xdg = System.getenv("XDG_CACHE_HOME");
            Path cache = (xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"), ".cache"))
                    .resolve("reknit");
            Files.createDirectories(cache);
            return cache.resolve(name);
        } catch (IOException | RuntimeException e) {
            return null; // no archive: the fast flags alone still save most of the time
        }
    }

    /**
     * Deletes this JDK's archives of earlier builds of the jar beside the given one: a rebuilt jar never
     * matches them again, and each is some 40 MB. Best effort: one in use stays mapped by its JVM.
     */
    static void deleteEarlierBuilds(Path archive) {
        String name = archive.getFileName().toString();
        int jdk = name.lastIndexOf('-');
        int stamp = name.lastIndexOf('-', jdk - 1);
        if (stamp < 0) return;
        String glob = name.substring(0, stamp + 1) + "*" + name.substring(jdk);
        try (DirectoryStream<Path> earlier = Files.newDirectoryStream(archive.toAbsolutePath().getParent(), glob)) {
            for (Path p : earlier) {
                if (!p.getFileName().toString().equals(name)) Files.deleteIfExists(p);
            }
        } catch (IOException | RuntimeException e) {
            // an archive left behind costs disk, not correctness
        }
    }

    static Optional<Path> ownJar() {
        try {
            var source = FastStart.class.getProtectionDomain().getCodeSource();
            if (source == null) return Optional.empty();
            Path p = Path.of(source.getLocation().toURI());
            return p.toString().endsWith(".jar") && Files.isRegularFile(p) ? Optional.of(p) : Optional.empty();
        } catch (URISyntaxException | RuntimeException e) {
            return Optional.empty();
        }
    }

    /**
     * The JVM options the user gave this JVM ({@code java -Xmx2g -jar ...}), read from /proc without loading
     * the management classes; where there is no /proc they are not passed on.
     */
    private static List<String> userJvmOptions() {
        try {
            byte[] raw = Files.readAllBytes(Path.of("/proc/self/cmdline"));
            List<String> argv = List.of(new String(raw, StandardCharsets.UTF_8).split("\0"));
            int jar = argv.indexOf("-jar");
            return jar <= 1 ? List.of() : new ArrayList<>(argv.subList(1, jar));
        } catch (IOException | RuntimeException e) {
            return List.of();
        }
    }
}
