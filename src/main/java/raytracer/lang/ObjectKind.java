package raytracer.lang;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import org.antlr.v4.runtime.Token;
import raytracer.geometry.Shape;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/**
 * A statement that makes an object: a shape with a material. {@link #build} returns the object
 * (it does not add it anywhere): the top level adds it to the scene, and a group kind, whose
 * block holds other objects ({@link #acceptsChildren()}), receives the objects of its nested
 * statements in {@link Context#children()}.
 *
 * <p>An object's block usually takes a {@value #MATERIAL} field, read with
 * {@code f.optionalMaterial(MATERIAL)}: an object without one takes its group's material, or its
 * instance's, or the default at the top level (the object's material is null until then). Every
 * object takes the transform fields {@link #TRANSFORM}, read by {@link #transform(Fields)};
 * {@link #fields(String...)} lists them after the kind's own.
 */
public interface ObjectKind extends StatementKind {

    /** The field that gives an object its material: a material's name or an inline block. */
    String MATERIAL = "material";

    /** The transform fields, read by {@link #transform(Fields)}. */
    List<String> TRANSFORM = List.of("scale", "rotate", "translate");

    /**
     * What an object is built in.
     *
     * @param files         where a statement reads the files the scene names (on this machine
     *                      through an {@link raytracer.input.InputFiles}, which checks their kind and
     *                      size and records them among the files the scene reads; or brought along)
     * @param children      the objects of the nested statements, in file order (empty unless
     *                      {@link #acceptsChildren()}); those whose statements had errors are left out
     * @param childKeywords the keyword of each of {@code children}'s statements, for messages about them
     * @param name          the name after the keyword ({@code object pawn { }}), or null
     * @param definitions   the groups defined so far by name ({@code define pawn { }})
     * @param nested        the number of nested statements written in the block, including those
     *                      left out of {@code children} for their errors
     */
    record Context(SceneFiles files, List<SceneObject> children, List<Token> childKeywords, Token name,
                   Definitions definitions, int nested) {
        public Context {
            children = List.copyOf(children);
            childKeywords = java.util.Collections.unmodifiableList(new ArrayList<>(childKeywords));
            if (childKeywords.size() != children.size()) {
                throw new IllegalArgumentException("one keyword per child is needed");
            }
        }

        /** A context without a name or definitions, its children's keywords unknown. */
        public Context(SceneFiles files, List<SceneObject> children) {
            this(files, children, java.util.Collections.nCopies(children.size(), null), null, name -> null,
                    children.size());
        }
    }

    /** The groups that {@code define} statements have made, looked up by the name that places them. */
    interface Definitions {
        /**
         * The group defined as {@code name}, or null when there is none (reported at the name: an
         * unknown name, with a suggestion, or a definition that comes later in the file).
         */
        SceneObject find(Token name);
    }

    /** The object, or null when an error has been reported. */
    SceneObject build(Fields f, Context context);

    /** The kind's own fields followed by {@value #MATERIAL} and the {@link #TRANSFORM} fields. */
    static List<String> fields(String... own) {
        List<String> all = new ArrayList<>(List.of(own));
        all.add(MATERIAL);
        all.addAll(TRANSFORM);
        return List.copyOf(all);
    }

    /**
     * The transform of the {@code scale}, {@code rotate} (degrees about x, then y, then z) and
     * {@code translate} fields, applied in that order whatever the order they are written in; the
     * identity when they are absent; null (reported) when a field is bad.
     */
    static Transform transform(Fields f) {
        if (!f.has("scale") && !f.has("rotate") && !f.has("translate")) {
            return Transform.IDENTITY; // what Transform.of gives for them, without its products
        }
        Vec3 scale = f.scale("scale");
        Vec3 rotate = f.vector("rotate", Vec3.ZERO, false);
        Vec3 translate = f.vector("translate", Vec3.ZERO, false);
        if (scale == null || rotate == null || translate == null) {
            return null;
        }
        try {
            return Transform.of(scale, rotate, translate);
        } catch (IllegalArgumentException e) {
            // Only a scale can make the map singular (its factors are the map's singular values).
            if (f.has("scale")) {
                f.errorAtValue("scale", "invalid transform: " + e.getMessage());
            } else {
                f.errorAtKeyword("invalid transform: " + e.getMessage());
            }
            return null;
        }
    }

    /**
     * The object of this kind with the shape {@code shape} makes; an IllegalArgumentException of
     * the model's constructors becomes an error at the keyword ("invalid sphere: ...") and null.
     */
    default SceneObject object(Fields f, Supplier<Shape> shape, Material material) {
        return f.construct(keyword(), () -> new SceneObject(keyword(), shape.get(), material));
    }
}
