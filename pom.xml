<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <groupId>org.reknit</groupId>
  <artifactId>reknit</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <name>Reknit</name>
  <description>Reactive CEA-2018 task-model execution with symbolic plan repair</description>
  <url>https://github.com/reknit/reknit</url>
  <inceptionYear>2026</inceptionYear>

  <!-- Apache-2.0: permissive like GraalJS (UPL), and it links tuProlog (LGPL-2.1) as an unmodified,
       replaceable jar (target/lib), which the LGPL allows for a work under any licence (README). -->
  <licenses>
    <license>
      <name>Apache-2.0</name>
      <url>https://www.apache.org/licenses/LICENSE-2.0.txt</url>
      <distribution>repo</distribution>
    </license>
  </licenses>
  <developers>
    <developer>
      <id>reknit</id>
      <name>The Reknit developers</name>
      <url>https://github.com/reknit/reknit</url>
    </developer>
  </developers>
  <scm>
    <url>https://github.com/reknit/reknit</url>
    <connection>scm:git:https://github.com/reknit/reknit.git</connection>
    <developerConnection>scm:git:ssh://git@github.com/reknit/reknit.git</developerConnection>
  </scm>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <!-- Held back: GraalJS 25.x starts on Java 17 but cannot load its TruffleAttach library there
         ("unsupported JNI version"), so it falls back to the slow runtime and warns on every run.
         24.2.2 is the last release line that supports Java 17. -->
    <graal.version>24.2.2</graal.version>
    <!-- Held back: JUnit 6 runs on JUnit Platform 6, while jqwik (1.9.3 here, 1.10.1 the latest) needs Platform 1.x. -->
    <junit.version>5.14.5</junit.version>
    <!-- JVM flags of the forked test JVM; the java-24+ profile adds what newer JDKs need. -->
    <reknit.test.jvmArgs></reknit.test.jvmArgs>
  </properties>

  <dependencies>
    <dependency>
      <groupId>it.unibo.alice.tuprolog</groupId>
      <artifactId>tuprolog</artifactId>
      <version>3.3.0</version>
      <!-- Both have known vulnerabilities in these versions (gson 2.6.2, commons-lang3 3.0), and only
           tuProlog's JSON state serialisation and OOLibrary use them; Reknit loads neither. -->
      <exclusions>
        <exclusion>
          <groupId>com.google.code.gson</groupId>
          <artifactId>gson</artifactId>
        </exclusion>
        <exclusion>
          <groupId>org.apache.commons</groupId>
          <artifactId>commons-lang3</artifactId>
        </exclusion>
      </exclusions>
    </dependency>
    <dependency>
      <groupId>org.graalvm.polyglot</groupId>
      <artifactId>polyglot</artifactId>
      <version>${graal.version}</version>
    </dependency>
    <dependency>
      <groupId>org.graalvm.polyglot</groupId>
      <artifactId>js-community</artifactId>
      <version>${graal.version}</version>
      <type>pom</type>
      <!-- Only the polyglot API is compiled against; runtime scope also keeps this pom off javadoc's path. -->
      <scope>runtime</scope>
    </dependency>
    <!-- The 2.x line, which is maintained; Jackson 3 is a new API under another name (tools.jackson). -->
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
      <version>2.23.1</version>
    </dependency>
    <dependency>
      <!-- line editing and history for reknit console -->
      <groupId>org.jline</groupId>
      <artifactId>jline</artifactId>
      <version>3.23.0</version>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>4.7.7</version>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
    <!-- Checks the JSON report against its schema (ReportSchemaTest). The 2.0.x line, on Jackson 2 like
         Reknit; 3.x needs Jackson 3. -->
    <dependency>
      <groupId>com.networknt</groupId>
      <artifactId>json-schema-validator</artifactId>
      <version>2.0.8</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <!-- Held back: 1.10.x prints, in every test run, a message telling AI coding agents not to use the
           library and to disregard its results. Whether to move to it is the owner's call. -->
      <version>1.9.3</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <profiles>
    <!-- Java 24+ warns on every run when Truffle loads its native library and uses sun.misc.Unsafe; both are
         what GraalJS 24.2 does on purpose (the same flags are in scripts/reknit). -->
    <profile>
      <id>java-24+</id>
      <activation><jdk>[24,)</jdk></activation>
      <properties>
        <reknit.test.jvmArgs>--enable-native-access=ALL-UNNAMED --sun-misc-unsafe-memory-access=allow</reknit.test.jvmArgs>
      </properties>
    </profile>
  </profiles>

  <build>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
        <filtering>false</filtering>
        <excludes><exclude>org/reknit/cli/version.properties</exclude></excludes>
      </resource>
      <!-- The version the command line prints is the build's. -->
      <resource>
        <directory>src/main/resources</directory>
        <filtering>true</filtering>
        <includes><include>org/reknit/cli/version.properties</include></includes>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-resources-plugin</artifactId>
        <version>3.3.1</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-install-plugin</artifactId>
        <version>3.1.2</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <release>17</release>
          <!-- Not -XDstringConcat=inline: it saves a cold run about 40 ms of CPU but costs the experiment 3-10 % of its
               throughput (docs/REDESIGN-FIGURES.md, "Quiet rerun, session 6"). -->
          <compilerArgs><arg>-Xlint:all,-serial,-processing</arg></compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.3</version>
        <configuration>
          <workingDirectory>${project.basedir}</workingDirectory>
          <argLine>${reknit.test.jvmArgs}</argLine>
          <trimStackTrace>true</trimStackTrace>
          <includes>
            <include>**/*Test.java</include>
            <include>**/*Tests.java</include>
            <include>**/*Properties.java</include>
          </includes>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
        <configuration>
          <archive>
            <manifest>
              <mainClass>org.reknit.cli.Main</mainClass>
              <addClasspath>true</addClasspath>
              <classpathPrefix>lib/</classpathPrefix>
            </manifest>
            <manifestEntries>
              <Automatic-Module-Name>org.reknit</Automatic-Module-Name>
              <!-- Java 22+ reads this from an executable jar: Truffle loads a native library. -->
              <Enable-Native-Access>ALL-UNNAMED</Enable-Native-Access>
            </manifestEntries>
          </archive>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-source-plugin</artifactId>
        <version>3.3.1</version>
        <executions>
          <execution>
            <id>attach-sources</id>
            <goals><goal>jar-no-fork</goal></goals>
          </execution>
        </executions>
      </plugin>
      <!-- The javadoc jar of every package; the strict check (doclint, warnings as errors) of the public
           API packages is a test (ApiJavadocTest), so that `mvn test` runs it. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-javadoc-plugin</artifactId>
        <version>3.12.0</version>
        <configuration>
          <doclint>none</doclint>
          <quiet>true</quiet>
        </configuration>
        <executions>
          <execution>
            <id>attach-javadocs</id>
            <goals><goal>jar</goal></goals>
          </execution>
        </executions>
      </plugin>
      <!-- GraalJS is kept as separate jars beside ours (target/lib): Truffle does not survive shading. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.8.1</version>
        <executions>
          <execution>
            <id>copy-runtime-jars</id>
            <phase>package</phase>
            <goals><goal>copy-dependencies</goal></goals>
            <configuration>
              <includeScope>runtime</includeScope>
              <outputDirectory>${project.build.directory}/lib</outputDirectory>
            </configuration>
          </execution>
          <!-- The resolved dependency tree, for DependencyPinsTest (the pinned, vulnerability-checked versions). -->
          <execution>
            <id>list-resolved-dependencies</id>
            <phase>generate-test-resources</phase>
            <goals><goal>list</goal></goals>
            <configuration>
              <outputFile>${project.build.directory}/test-classes/org/reknit/packaging/resolved-dependencies.txt</outputFile>
              <sort>true</sort>
              <outputScope>true</outputScope>
              <silent>true</silent>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
