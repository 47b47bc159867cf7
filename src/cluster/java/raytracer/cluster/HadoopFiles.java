package raytracer.cluster;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.util.UUID;
import java.util.regex.Pattern;
import org.apache.hadoop.conf.Configuration;
import org.apache.hadoop.fs.FileSystem;
import org.apache.hadoop.fs.LocalFileSystem;
import org.apache.hadoop.fs.Path;
import raytracer.image.ImageFiles;
import raytracer.image.ImageFormat;

/**
 * Files on the file systems Spark reaches through Hadoop ({@code file://}, {@code hdfs://},
 * {@code s3a://}, ...): where executors write frames when the user names a shared output.
 * Stateless.
 */
final class HadoopFiles {

    private static final Pattern URI = Pattern.compile("^[A-Za-z][A-Za-z0-9+.-]*://.*");

    private HadoopFiles() {
    }

    /** Whether {@code output} is a URI ({@code scheme://...}) rather than a path of the driver's machine. */
    static boolean isUri(String output) {
        return URI.matcher(output).matches();
    }

    private static FileSystem fileSystem(Path path, Configuration conf) throws IOException {
        FileSystem fs = path.getFileSystem(conf);
        // The plain local file system: the checksummed one would leave a .crc file beside each frame.
        return fs instanceof LocalFileSystem local ? local.getRaw() : fs;
    }

    /**
     * Writes {@code bytes} to {@code uri} so that the file appears whole or not at all: into a
     * temporary file in the same folder, then renamed over the target (atomic on HDFS and local
     * file systems; on S3 the object appears only once complete whatever the rename does).
     */
    static void write(String uri, byte[] bytes, Configuration conf) throws IOException {
        Path target = new Path(uri);
        FileSystem fs = fileSystem(target, conf);
        Path tmp = new Path(target.getParent(), "." + target.getName() + "." + UUID.randomUUID() + ".part");
        boolean done = false;
        try {
            try (OutputStream out = fs.create(tmp, true)) {
                out.write(bytes);
            }
            if (!fs.rename(tmp, target)) {
                // Some file systems (HDFS) do not rename over an existing file.
                fs.delete(target, false);
                if (!fs.rename(tmp, target)) {
                    throw new IOException("cannot move " + tmp + " to " + target);
                }
            }
            done = true;
        } finally {
            if (!done) {
                fs.delete(tmp, false);
            }
        }
    }

    /** The bytes of {@code uri}, or null if there is no such file. */
    static InputStream openIfExists(String uri, Configuration conf) throws IOException {
        Path p = new Path(uri);
        FileSystem fs = fileSystem(p, conf);
        return fs.exists(p) ? fs.open(p) : null;
    }

    /**
     * {@code image} encoded in {@code format}, as the desktop program writes it: through
     * {@link ImageFiles}, into a temporary file of this machine, read back.
     */
    static byte[] encode(BufferedImage image, ImageFormat format) throws IOException {
        java.nio.file.Path tmp = java.nio.file.Files.createTempFile("raytracer-", "." + format.extension());
        try {
            ImageFiles.write(image, tmp, format);
            return java.nio.file.Files.readAllBytes(tmp);
        } finally {
            java.nio.file.Files.deleteIfExists(tmp);
        }
    }

    /** {@code conf} as bytes, to travel to the executors with the job. */
    static byte[] serialize(Configuration conf) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (DataOutputStream out = new DataOutputStream(bytes)) {
            conf.write(out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return bytes.toByteArray();
    }

    static Configuration deserialize(byte[] bytes) {
        Configuration conf = new Configuration(false);
        try (DataInputStream in = new DataInputStream(new ByteArrayInputStream(bytes))) {
            conf.readFields(in);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return conf;
    }
}
