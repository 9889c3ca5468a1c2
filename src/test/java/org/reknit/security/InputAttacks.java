package org.reknit.security;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The attacks of issue 9's input part, generated: each class of attack comes as many variants, each a model
 * (and sometimes a scenario) written into a folder, and the command line to run on it.
 */
final class InputAttacks {
    static final Path DOOR = Path.of("models/door.xml");
    static final Path DOOR_SCENARIO = Path.of("models/door.scenario.json");
    static final String HEAD = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    static final String ROOT = "<taskModel about=\"urn:attack\" xmlns=\"http://ce.org/cea-2018\">";
    /** The attributes that hold names, each of which is bounded (LoaderLimits.maxNameLength). */
    static final List<String> NAME_ATTRIBUTES = List.of("about", "id", "name", "type", "goal", "task", "slot");

    private InputAttacks() {
    }

    /** One attack: what it is, and the arguments of the command line once its files are written into a folder. */
    record Attack(String label, Writer files) {
        String[] args(Path dir) {
            try {
                return files.write(dir);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
    }

    interface Writer {
        String[] write(Path dir) throws IOException;
    }

    static String door() {
        return read(DOOR);
    }

    static String read(Path p) {
        try {
            return Files.readString(p, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static Path write(Path dir, String name, String text) throws IOException {
        return Files.writeString(dir.resolve(name), text, StandardCharsets.UTF_8);
    }

    static Path write(Path dir, String name, byte[] bytes) throws IOException {
        return Files.write(dir.resolve(name), bytes);
    }

    /** A model validated without the script pass: these attacks are on the reading of the file. */
    static Attack validating(String label, String xml) {
        return new Attack(label, dir -> new String[]{"validate", "--no-script-check", write(dir, "m.xml", xml).toString()});
    }

    static Attack validatingBytes(String label, byte[] bytes) {
        return new Attack(label, dir -> new String[]{"validate", "--no-script-check", write(dir, "m.xml", bytes).toString()});
    }

    // ---- bad bytes: every non-ASCII byte alone, in three places of a real model ----

    static List<Attack> encoding() {
        List<Attack> out = new ArrayList<>();
        byte[] door = door().getBytes(StandardCharsets.UTF_8);
        String text = door();
        int[] places = {text.indexOf("Transport\""), text.indexOf("world.robot.room ==="), text.indexOf("<!--") + 5};
        for (int b = 0x80; b <= 0xFF; b++) {
            for (int place : places) {
                byte[] bad = new byte[door.length + 1];
                System.arraycopy(door, 0, bad, 0, place);
                bad[place] = (byte) b;
                System.arraycopy(door, place, bad, place + 1, door.length - place);
                out.add(validatingBytes(String.format("byte 0x%02X at %d", b, place), bad));
            }
        }
        for (String enc : List.of("FOO-9", "UTF-7x", "x-unknown", "EBCDIC-XYZ", "UTF-32")) {
            out.add(validating("declared encoding " + enc, text.replace("encoding=\"UTF-8\"", "encoding=\"" + enc + "\"")));
        }
        byte[] truncated = (HEAD + ROOT + "<task id=\"A\"/></taskModel>").getBytes(StandardCharsets.UTF_8);
        byte[] cut = new byte[truncated.length + 2];
        System.arraycopy(truncated, 0, cut, 0, truncated.length);
        cut[truncated.length] = (byte) 0xE2;
        cut[truncated.length + 1] = (byte) 0x82;
        out.add(validatingBytes("a multi-byte character cut at the end", cut));
        byte[] bom16 = new byte[door.length + 2];
        bom16[0] = (byte) 0xFE;
        bom16[1] = (byte) 0xFF;
        System.arraycopy(door, 0, bom16, 2, door.length);
        out.add(validatingBytes("a UTF-16 byte order mark before UTF-8 text", bom16));
        return out;
    }

    // ---- sizes the model controls ----

    static List<Attack> limits() {
        List<Attack> out = new ArrayList<>();
        for (int depth : new int[]{201, 1_000, 100_000}) {
            out.add(validating("elements nested " + depth + " deep", HEAD + ROOT + "<task id=\"A\">"
                    + "<x:e xmlns:x=\"urn:x\">".repeat(1) + "<x:e>".repeat(depth) + "</x:e>".repeat(depth + 1) + "</task></taskModel>"));
        }
        for (int n : new int[]{65, 10_001, 50_000}) {
            StringBuilder attrs = new StringBuilder();
            for (int i = 0; i < n; i++) attrs.append(" a").append(i).append("=\"x\"");
            out.add(validating(n + " attributes on one element", HEAD + ROOT + "<task id=\"A\"" + attrs + "/></taskModel>"));
        }
        for (int n : new int[]{1_001, 200_000}) {
            StringBuilder decl = new StringBuilder();
            for (int i = 0; i < n; i++) decl.append(" xmlns:p").append(i).append("=\"urn:x:").append(i).append('"');
            out.add(validating(n + " namespace declarations on the root", HEAD + "<taskModel about=\"urn:a\" xmlns=\"http://ce.org/cea-2018\""
                    + decl + "><task id=\"A\"/></taskModel>"));
        }
        for (int n : new int[]{1_001, 100_000}) {
            StringBuilder els = new StringBuilder();
            for (int i = 0; i < n; i++) els.append("<x:e xmlns:x=\"urn:x:").append(i).append("\"/>");
            out.add(validating(n + " namespace declarations, one per element", HEAD + ROOT + "<task id=\"A\">" + els + "</task></taskModel>"));
        }
        for (String attribute : NAME_ATTRIBUTES) {
            for (int length : new int[]{257, 100_000, 3_000_000}) {
                out.add(validating(attribute + "= of " + length + " characters", withName(attribute, "N".repeat(length))));
            }
        }
        out.add(validating("200,001 tasks", HEAD + ROOT + many(200_001, i -> "<task id=\"t" + i + "\"/>") + "</taskModel>"));
        out.add(validating("10,001 objects", world(many(10_001, i -> "<s:object name=\"o" + i + "\" type=\"T\" value=\"1\"/>"))));
        out.add(validating("100,001 fluents", world("<s:object name=\"o\" type=\"T\" value=\"1\"/>"
                + many(100_001, i -> "<s:fluent atom=\"f" + i + "(X:T)\" probe=\"true\"/>"))));
        out.add(validating("a file of 10 MB and one byte", HEAD + ROOT + "<!--" + " ".repeat(10 * 1024 * 1024) + "--></taskModel>"));
        return out;
    }

    /** A small valid model with {@code value} in the given name attribute. */
    static String withName(String attribute, String value) {
        String about = attribute.equals("about") ? value : "urn:attack";
        String id = attribute.equals("id") ? value : "A";
        String name = attribute.equals("name") ? value : "s";
        String type = attribute.equals("type") ? value : "Number";
        String goal = attribute.equals("goal") ? value : "B";
        String task = attribute.equals("task") ? value : "B";
        String slot = attribute.equals("slot") ? value : "x";
        return HEAD + "<taskModel about=\"" + about + "\" xmlns=\"http://ce.org/cea-2018\">"
                + "<task id=\"" + id + "\"><subtasks id=\"r\"><step name=\"" + name + "\" task=\"" + task + "\"/>"
                + "<binding slot=\"$" + name + "." + slot + "\" value=\"1\"/></subtasks></task>"
                + "<task id=\"B\"><input name=\"x\" type=\"" + type + "\"/></task>"
                + "<subtasks id=\"r2\" goal=\"" + goal + "\"/></taskModel>";
    }

    static String world(String body) {
        return HEAD + "<taskModel about=\"urn:attack\" xmlns=\"http://ce.org/cea-2018\" xmlns:s=\"urn:reknit:symbolic:1\">"
                + "<s:world>" + body + "</s:world><task id=\"A\"/></taskModel>";
    }

    static String many(int n, java.util.function.IntFunction<String> item) {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < n; i++) sb.append(item.apply(i)).append('\n');
        return sb.toString();
    }

    // ---- "did you mean" on names and candidates the input controls ----

    static List<Attack> didYouMean() {
        List<Attack> out = new ArrayList<>();
        for (int length : new int[]{257, 10_000, 3_000_000}) {
            out.add(new Attack("--goal of " + length + " characters", dir -> new String[]{"run", DOOR.toString(),
                    "--goal", "G".repeat(length)}));
        }
        out.add(new Attack("a scenario goal of 900,000 characters", dir -> new String[]{"run", DOOR.toString(), "--scenario",
                write(dir, "s.json", "{\"goal\": \"" + "G".repeat(900_000) + "\"}").toString()}));
        for (int n : new int[]{1_200, 95_000}) {
            out.add(validating(n + " misspelt task references", HEAD + ROOT
                    + many(n, i -> String.format("<task id=\"Task%06d\"><subtasks id=\"r%d\"><step name=\"s\" task=\"Tsak%06d\"/></subtasks></task>", i, i, i))
                    + "</taskModel>"));
        }
        out.add(validating("40,000 bindings naming no step of a 2,000-step recipe", HEAD + ROOT + "<task id=\"A\"><subtasks id=\"r\">"
                + many(2_000, i -> "<step name=\"step" + i + "\" task=\"B\"/>") + many(40_000, i -> "<binding slot=\"$stpe" + i + ".x\" value=\"1\"/>")
                + "</subtasks></task><task id=\"B\"><input name=\"x\"/></task></taskModel>"));
        out.add(new Attack("20,000 events naming unknown tasks of a 20,000-task model", dir -> {
            Path model = write(dir, "m.xml", HEAD + ROOT + many(20_000, i -> "<task id=\"Task" + i + "\"/>") + "</taskModel>");
            Path scenario = write(dir, "s.json", "{\"goal\": \"Task1\", \"events\": ["
                    + String.join(",", many(20_000, i -> "{\"before\": \"Tsak" + i + "\", \"script\": \"1\"}").strip().split("\n")) + "]}");
            return new String[]{"run", model.toString(), "--scenario", scenario.toString()};
        }));
        return out;
    }

    // ---- structures a model or scenario makes deep ----

    static List<Attack> recursion() {
        List<Attack> out = new ArrayList<>();
        for (int n : new int[]{5_000, 50_000}) {
            out.add(validating("an unordered recipe whose " + n + " steps each require the next", HEAD + ROOT
                    + "<task id=\"A\"><subtasks id=\"r\" ordered=\"false\">"
                    + many(n, i -> "<step name=\"s" + i + "\" task=\"B\"" + (i + 1 < n ? " requires=\"s" + (i + 1) + "\"" : "") + "/>")
                    + "</subtasks></task><task id=\"B\"/></taskModel>"));
            out.add(validating("a requires cycle through " + n + " steps", HEAD + ROOT
                    + "<task id=\"A\"><subtasks id=\"r\" ordered=\"false\">"
                    + many(n, i -> "<step name=\"s" + i + "\" task=\"B\" requires=\"s" + ((i + 1) % n) + "\"/>")
                    + "</subtasks></task><task id=\"B\"/></taskModel>"));
        }
        for (int depth : new int[]{33, 1_000, 100_000}) {
            out.add(new Attack("a scenario nested " + depth + " deep", dir -> new String[]{"run", DOOR.toString(), "--scenario",
                    write(dir, "s.json", "{\"goal\": \"Transport\", \"description\": " + "[".repeat(depth) + "]".repeat(depth) + "}").toString()}));
        }
        return out;
    }

    // ---- probes: one per combination of objects ----

    static List<Attack> probes() {
        List<Attack> out = new ArrayList<>();
        for (int arity : new int[]{2, 3, 4}) {
            out.add(new Attack("300 rooms and a fluent of " + arity + " rooms", dir -> new String[]{"run",
                    write(dir, "m.xml", manyRooms(300, arity)).toString(), "--scenario", DOOR_SCENARIO.toString()}));
        }
        return out;
    }

    /** The door with {@code rooms} more rooms and a fluent over {@code arity} of them. */
    static String manyRooms(int rooms, int arity) {
        List<String> vars = new ArrayList<>();
        for (int i = 0; i < arity; i++) vars.add("R" + i + ":Room");
        return door().replace("world.box.room = world.rooms.room1;", "world.box.room = world.rooms.room1;\n"
                        + "for (var i = 0; i &lt; " + rooms + "; i++) world.rooms['r' + i] = new Room('r' + i);")
                .replace("<s:fluent atom=\"handempty\"", "<s:fluent atom=\"link(" + String.join(", ", vars)
                        + ")\" probe=\"false\"/>\n    <s:fluent atom=\"handempty\"");
    }

    // ---- files that are not model files ----

    static List<Attack> files() {
        List<Attack> out = new ArrayList<>();
        List<String> odd = new ArrayList<>(List.of("a directory", "a FIFO", "a file of 11 MB of zeros", "a symbolic link to a FIFO"));
        for (String dev : List.of("/dev/zero", "/dev/urandom", "/dev/null")) if (Files.exists(Path.of(dev))) odd.add(dev);
        for (String what : odd) {
            out.add(new Attack(what + " as a model", dir -> new String[]{"validate", odd(dir, what).toString()}));
            out.add(new Attack(what + " as a model to run", dir -> new String[]{"run", odd(dir, what).toString(), "--goal", "Transport"}));
            out.add(new Attack(what + " as a scenario", dir -> new String[]{"run", DOOR.toString(), "--scenario", odd(dir, what).toString()}));
        }
        return out;
    }

    private static Path odd(Path dir, String what) throws IOException {
        switch (what) {
            case "a directory":
                return Files.createDirectories(dir.resolve("folder.xml"));
            case "a FIFO":
                return fifo(dir.resolve("fifo.xml"));
            case "a symbolic link to a FIFO":
                return Files.createSymbolicLink(dir.resolve("link.xml"), fifo(dir.resolve("fifo2")));
            case "a file of 11 MB of zeros":
                return write(dir, "zeros.xml", new byte[11 * 1024 * 1024]);
            default:
                return Path.of(what);
        }
    }

    /** A named pipe, made with mkfifo; nobody ever writes to it, so opening it for reading would block. */
    static Path fifo(Path at) throws IOException {
        try {
            Process p = new ProcessBuilder("mkfifo", at.toString()).inheritIO().start();
            if (p.waitFor() != 0) throw new IOException("mkfifo failed");
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException(e);
        }
        return at;
    }

    static boolean canMakeFifos() {
        try {
            return new ProcessBuilder("mkfifo", "--version").start().waitFor() == 0;
        } catch (IOException | InterruptedException e) {
            return false;
        }
    }
}
