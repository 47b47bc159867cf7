package raytracer.lang;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.antlr.v4.runtime.Token;

/**
 * The names visible at a place of a scene: its own (the lets of one body, a loop's variable, a
 * macro's parameters) and those of the scopes around it. Names are lexically scoped: a body sees
 * the names of the scope it is written in that were defined before it, and a macro's body those
 * defined before the macro. One per body run; not thread-safe.
 */
final class Scope {

    /**
     * What a name stands for: a value (null when its definition had an error, already reported), or
     * a macro.
     *
     * @param where the name in its definition (null for the predefined names)
     */
    record Binding(String name, Value value, SceneBuilder.Macro macro, Token where, int index) {
    }

    /** Few names per scope: a list, with a map once there are more. */
    private static final int MAP_FROM = 8;

    private final Scope parent;
    /** How many of the parent's bindings this scope sees (those defined before it). */
    private final int parentLimit;
    private final List<Binding> bindings = new ArrayList<>(2);
    private Map<String, Binding> map;

    private Scope(Scope parent, int parentLimit) {
        this.parent = parent;
        this.parentLimit = parentLimit;
    }

    /** A scope with no parent (the predefined names). */
    static Scope root() {
        return new Scope(null, 0);
    }

    /** A scope inside this one that sees the names defined in this one so far. */
    Scope child() {
        return new Scope(this, bindings.size());
    }

    /** A scope inside this one that sees only the first {@code limit} names defined in it (a macro's body). */
    Scope child(int limit) {
        return new Scope(this, limit);
    }

    /** How many names are defined in this scope. */
    int size() {
        return bindings.size();
    }

    Scope parent() {
        return parent;
    }

    /** Defines a name here. */
    Binding define(String name, Value value, SceneBuilder.Macro macro, Token where) {
        Binding b = new Binding(name, value, macro, where, bindings.size());
        bindings.add(b);
        if (map != null) {
            map.put(name, b);
        } else if (bindings.size() > MAP_FROM) {
            map = new HashMap<>();
            for (Binding x : bindings) {
                map.put(x.name(), x);
            }
        }
        return b;
    }

    /** The binding of {@code name} in this scope itself, or null. */
    Binding own(String name) {
        return own(name, Integer.MAX_VALUE);
    }

    private Binding own(String name, int limit) {
        if (map != null) {
            Binding b = map.get(name);
            return b != null && b.index() < limit ? b : null;
        }
        int n = Math.min(limit, bindings.size());
        for (int i = n - 1; i >= 0; i--) {
            Binding b = bindings.get(i);
            if (b.name().equals(name)) {
                return b;
            }
        }
        return null;
    }

    /** The binding {@code name} stands for here, or null when it is not defined (or not yet). */
    Binding lookup(String name) {
        Binding b = own(name);
        if (b != null) {
            return b;
        }
        int limit = parentLimit;
        for (Scope s = parent; s != null; s = s.parent) {
            b = s.own(name, limit);
            if (b != null) {
                return b;
            }
            limit = s.parentLimit;
        }
        return null;
    }

    /** The most names {@link #visibleNames()} gives: a spelling suggestion looks among these. */
    static final int MAX_SUGGESTED = 10_000;

    /**
     * The names visible here, for spelling suggestions: the innermost first, at most
     * {@link #MAX_SUGGESTED} of them (so that the suggestions of many misspelt names in a scene of
     * very many names cost time in proportion to the scene).
     */
    List<String> visibleNames() {
        List<String> names = new ArrayList<>();
        int limit = Integer.MAX_VALUE;
        for (Scope s = this; s != null && names.size() < MAX_SUGGESTED; s = s.parent) {
            for (int i = Math.min(limit, s.bindings.size()) - 1; i >= 0 && names.size() < MAX_SUGGESTED; i--) {
                names.add(s.bindings.get(i).name());
            }
            limit = s.parentLimit;
        }
        return names;
    }
}
