/**
 * The command line (picocli): {@code render} turns a scene file into an image headless,
 * {@code bench} renders the fixed benchmark scenes and prints their figures, {@code accuracy}
 * runs the speed-versus-error study; with no subcommand the program opens the window. The
 * outermost layer with {@code raytracer.ui}.
 */
package raytracer.cli;
