/**
 * The speed-versus-error study: a fixed set of scenes built in code, the error of an image
 * against a reference (RMSE, maximum error, PSNR, share of pixels off), timed renders of each
 * sampling, depth and cutoff setting, and the report with its table and plots. Depends on the
 * renderer, the scene model and the image layer; the command line runs it.
 */
package raytracer.accuracy;
