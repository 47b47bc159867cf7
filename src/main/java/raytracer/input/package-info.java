/**
 * Input that may be hostile, read and shown safely. {@link raytracer.input.InputFiles} is the one
 * place that opens the files a scene reads (the scene file, its meshes): only regular files of
 * data, never more than a stated number of bytes, gzip handled with its own limit, every failure
 * an {@link raytracer.input.InputException} with a plain reason. {@link raytracer.input.Printable}
 * makes text from such files safe to print: control characters escaped, long text cut. Depends on
 * nothing else in the program.
 */
package raytracer.input;
