package raytracer.lang;

import java.util.ArrayList;
import java.util.List;

/**
 * The macro calls and includes that led to the code being evaluated, innermost first: the chain
 * of a {@link SceneError}. A persistent list: pushing an origin shares the rest, so that every
 * value can carry the chain it was made in at no cost. Immutable; thread-safe.
 */
final class Chain {

    /** The top level of the scene file. */
    static final Chain EMPTY = new Chain(null, null);

    private final SceneError.Origin head;
    private final Chain tail;
    private final int size;
    private List<SceneError.Origin> list;
    private String key;

    private Chain(SceneError.Origin head, Chain tail) {
        this.head = head;
        this.tail = tail;
        this.size = tail == null ? 0 : tail.size + 1;
    }

    /** This chain inside {@code origin}: {@code origin} first, then this chain. */
    Chain push(SceneError.Origin origin) {
        return new Chain(origin, this);
    }

    boolean isEmpty() {
        return size == 0;
    }

    int size() {
        return size;
    }

    /**
     * The chain of a macro body: the call, then the steps that led to the call that are not
     * already those of the macro's definition (for a recursive call: the outer calls), then the
     * chain of the definition (the includes of the file the macro is written in).
     *
     * @param call       the call
     * @param callChain  the chain of the call site
     * @param definition the chain in which the macro was defined
     */
    static Chain ofCall(SceneError.Origin call, Chain callChain, Chain definition) {
        List<SceneError.Origin> before = new ArrayList<>();
        for (Chain c = callChain; c != definition && !c.isEmpty(); c = c.tail) {
            before.add(c.head);
        }
        Chain result = definition;
        for (int i = before.size() - 1; i >= 0; i--) {
            result = result.push(before.get(i));
        }
        return result.push(call);
    }

    /** The origins, innermost first. */
    List<SceneError.Origin> toList() {
        if (list == null) {
            List<SceneError.Origin> l = new ArrayList<>(size);
            for (Chain c = this; !c.isEmpty(); c = c.tail) {
                l.add(c.head);
            }
            list = List.copyOf(l);
        }
        return list;
    }

    /** The places of the origins (without the arguments of the calls), to tell apart two ways to one place. */
    String key() {
        if (key == null) {
            StringBuilder sb = new StringBuilder();
            for (Chain c = this; !c.isEmpty(); c = c.tail) {
                sb.append('|').append(c.head.file()).append(':').append(c.head.line()).append(':').append(c.head.column());
            }
            key = sb.toString();
        }
        return key;
    }
}
