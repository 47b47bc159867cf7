package raytracer.image;

import java.awt.color.ColorSpace;
import java.awt.image.ColorModel;
import java.awt.image.IndexColorModel;
import java.awt.image.SampleModel;
import java.util.Locale;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriter;
import javax.imageio.spi.ImageWriterSpi;
import javax.imageio.stream.ImageOutputStream;

/**
 * The ImageIO service of {@link PngImageWriter}: PNG for RGB and RGBA images of 8 or 16 bits a
 * sample (straight alpha). Registered under {@code META-INF/services}, so that
 * {@code ImageIO.getImageWritersByFormatName("png")} lists it beside the JDK's writer, which
 * stays the one for every other kind of image (grey, palette, premultiplied).
 */
public final class PngImageWriterSpi extends ImageWriterSpi {

    public PngImageWriterSpi() {
        super("raytracer", "1.0", new String[] {"png", "PNG"}, new String[] {"png"}, new String[] {"image/png"},
                PngImageWriter.class.getName(), new Class<?>[] {ImageOutputStream.class}, null,
                false, null, null, null, null, false, null, null, null, null);
    }

    @Override
    public boolean canEncodeImage(ImageTypeSpecifier type) {
        ColorModel cm = type.getColorModel();
        SampleModel sm = type.getSampleModel();
        if (cm instanceof IndexColorModel || cm.getColorSpace().getType() != ColorSpace.TYPE_RGB
                || cm.isAlphaPremultiplied() || sm.getNumBands() != (cm.hasAlpha() ? 4 : 3)) {
            return false;
        }
        int bits = sm.getSampleSize(0);
        for (int b = 1; b < sm.getNumBands(); b++) {
            if (sm.getSampleSize(b) != bits) {
                return false;
            }
        }
        return bits == 8 || bits == 16;
    }

    @Override
    public ImageWriter createWriterInstance(Object extension) {
        return new PngImageWriter(this);
    }

    @Override
    public String getDescription(Locale locale) {
        return "PNG writer for RGB and RGBA images of 8 or 16 bits (PNGJ)";
    }
}
