package raytracer.input;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

/** The files of the hostile-input corpus, {@code src/test/resources/hostile}. */
public final class HostileCorpus {

    public static final Path DIR = Path.of("src/test/resources/hostile");

    private HostileCorpus() {
    }

    /** The corpus files whose names end in {@code suffix}, sorted. */
    public static Stream<Path> files(String suffix) {
        try (Stream<Path> s = Files.list(DIR)) {
            return s.filter(p -> p.getFileName().toString().endsWith(suffix)).sorted().toList().stream();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
