/*
 * The scene language. See docs/scene-language.md for the user's description.
 *
 * (Named SceneLanguage rather than Scene: a grammar called Scene would generate a class
 * raytracer.lang.SceneParser, the name of the public entry point.)
 *
 * The grammar knows the forms of statements, not their words: a statement is a keyword followed
 * by a value (`ambient 0.1`), by a block (`sphere { ... }`), or by a name and a block
 * (`material chrome { ... }`, `light directional { ... }`). A block holds fields (a name followed
 * by one or more values) and nested statements. Which words are keywords is the registry's,
 * StatementKinds: the lexer looks every word up there and types a keyword by the form of its
 * statement (VALUE_KEYWORD, NAMED_KEYWORD, BLOCK_KEYWORD; FIELD_KEYWORD for a keyword that is also
 * a field's name, `material`, which defines a named value at the top level and is a field inside
 * a block), so that every decision of the parser is made on the next token, as with keywords
 * written in the grammar. Which fields a statement accepts, how many values each takes, their
 * types and ranges are checked by SceneBuilder and the statement's kind, which can then name the
 * statement and the field in their messages ("unknown field 'radiu' in sphere") instead of
 * failing with a bare syntax error. A new statement needs no change here.
 */
grammar SceneLanguage;

tokens { VALUE_KEYWORD, NAMED_KEYWORD, BLOCK_KEYWORD, FIELD_KEYWORD, FLAG }

@lexer::members {
    /** The type of a word: IDENT, or the keyword type of the form its statement takes. */
    private static int wordType(String word) {
        if (StatementKinds.isFlag(word)) {
            return SceneLanguageParser.FLAG;
        }
        if (!StatementKinds.isKeyword(word)) {
            return IDENT;
        }
        if (StatementKinds.isFieldName(word)) {
            return SceneLanguageParser.FIELD_KEYWORD;
        }
        if (StatementKinds.takesValue(word)) {
            return SceneLanguageParser.VALUE_KEYWORD;
        }
        return StatementKinds.takesName(word) ? SceneLanguageParser.NAMED_KEYWORD : SceneLanguageParser.BLOCK_KEYWORD;
    }
}

@parser::members {
    /** Open braces (by token index) that a '}' later in the file closes; computed on first use. */
    private java.util.BitSet closedBraces;

    /**
     * Whether the keyword ahead starts a nested statement: in the block of a statement that takes
     * nested statements, or in any block that is closed later in the file when the keyword is
     * followed by what its statement starts with (the builder then reports a nested statement that
     * its block does not take). Otherwise, in a block that takes none, the keyword is where the
     * block should have been closed: "expected '}' but found 'plane'".
     */
    boolean childAllowed() {
        BlockContext block = enclosingBlock();
        if (block == null) {
            return false;
        }
        ParserRuleContext owner = block.getParent();
        if (owner instanceof StatementContext && StatementKinds.acceptsChildren(owner.getStart().getText())) {
            return true;
        }
        return isClosed(block.getStart()) && opensStatement();
    }

    /**
     * Whether the next token is the keyword of a statement that cannot be nested here: in a block,
     * where {@link #childAllowed()} does not hold. SyntaxErrorStrategy reports it.
     */
    boolean refusedKeywordAhead() {
        int t = _input.LA(1);
        return (t == VALUE_KEYWORD || t == NAMED_KEYWORD || t == BLOCK_KEYWORD) && enclosingBlock() != null
                && !childAllowed();
    }

    private BlockContext enclosingBlock() {
        for (ParserRuleContext c = _ctx; c != null; c = c.getParent()) {
            if (c instanceof BlockContext b) {
                return b;
            }
        }
        return null;
    }

    /** Whether the keyword ahead is followed by the start of its statement's value, name or block. */
    private boolean opensStatement() {
        int next = _input.LA(2);
        switch (_input.LA(1)) {
            case VALUE_KEYWORD:
                return next == NUMBER || next == LANGLE || next == RGB || next == HEX_COLOR || next == STRING
                        || next == LBRACE;
            case NAMED_KEYWORD:
                return next == LBRACE || next == IDENT && _input.LA(3) == LBRACE;
            default:
                return next == LBRACE;
        }
    }

    /**
     * In an unknown statement (a misspelt keyword): whether the word ahead is still part of it. A
     * word after a block, or followed by a block, starts the next statement, unless it comes right
     * after the unknown keyword (the kind of a misspelt light, the name of a misspelt material).
     */
    private boolean unknownGoesOn() {
        Token previous = _input.LT(-1);
        return previous == _ctx.getStart()
                || previous.getType() != RBRACE && _input.LA(2) != LBRACE;
    }

    private boolean isClosed(Token brace) {
        if (closedBraces == null) {
            closedBraces = new java.util.BitSet();
            java.util.ArrayDeque<Integer> open = new java.util.ArrayDeque<>();
            for (int i = 0; i < _input.size(); i++) {
                int type = _input.get(i).getType();
                if (type == LBRACE) {
                    open.push(i);
                } else if (type == RBRACE && !open.isEmpty()) {
                    closedBraces.set(open.pop());
                }
            }
        }
        return brace.getType() == LBRACE && closedBraces.get(brace.getTokenIndex());
    }
}

// ---------------------------------------------------------------------------------- parser

scene
    : ( statement | definition | unknownStatement )* EOF
    ;

statement
    : keyword=VALUE_KEYWORD value                                   # valueStatement
    | keyword=NAMED_KEYWORD name=IDENT? block                       # namedStatement
    | keyword=BLOCK_KEYWORD block                                   # blockStatement
    ;

// `material chrome { ... }`: a keyword that is also a field's name is a statement only at the top
// level; inside a block it is the field, whose value is the name of such a definition or a block.
definition
    : keyword=FIELD_KEYWORD name=IDENT? block
    ;

// A misspelt keyword: parsed here so that the builder can name it and the parser does not lose its
// way in the block that follows.
unknownStatement
    : keyword=IDENT ( value | {unknownGoesOn()}? IDENT )*
    ;

block
    : '{' ( field | {childAllowed()}? statement )* '}'
    ;

// A flag is a field written without a value (`open` in a cylinder). The lexer types the words
// that some statement registers as flags (StatementKinds.isFlag) as FLAG, so that a value left
// out after any other field is still "expected a value after 'radius'".
field
    : key=FIELD_KEYWORD name=IDENT              # nameField
    | key=(IDENT | FIELD_KEYWORD) value+        # valueField
    | key=FLAG                                  # flagField
    ;

value
    : NUMBER                                                # numberValue
    | '<' x=NUMBER ',' y=NUMBER (',' z=NUMBER)? '>'         # vectorValue   // <u, v>: a pair
    | RGB '(' r=NUMBER ',' g=NUMBER ',' b=NUMBER ')'        # rgbValue
    | HEX_COLOR                                             # hexColorValue
    | STRING                                                # stringValue
    | block                                                 # blockValue
    ;

// ----------------------------------------------------------------------------------- lexer

RGB        : 'rgb' ;

LBRACE : '{' ;
RBRACE : '}' ;
LANGLE : '<' ;
RANGLE : '>' ;
LPAREN : '(' ;
RPAREN : ')' ;
COMMA  : ',' ;

// -2  +3  .5  5.  1e-3  2.5E+2
NUMBER
    : SIGN? ( DIGITS ( '.' DIGITS? )? | '.' DIGITS ) ( [eE] SIGN? DIGITS )?
    ;

// Anything that starts like a number and runs on (1e, 10px, 1.2.3) is one token, so that the
// builder reports "malformed number '10px'" instead of a number followed by a stray name. It is
// typed NUMBER; the builder rejects any NUMBER text that is not of the form above.
MALFORMED_NUMBER
    : SIGN? ( DIGIT | '.' ) [0-9a-zA-Z_.]* -> type(NUMBER)
    ;

// #rrggbb; any other run of letters and digits after '#' is kept whole and rejected by the builder.
HEX_COLOR
    : '#' [0-9a-zA-Z_]*
    ;

STRING
    : '"' ~["\r\n]* '"'
    ;

// Kept as a STRING token (so that parsing goes on) and reported by SceneParser.
UNTERMINATED_STRING
    : '"' ~["\r\n]* -> type(STRING)
    ;

// A word; a statement keyword (a word of the registry) takes the type of its form.
IDENT
    : [a-zA-Z_] [a-zA-Z_0-9]* { setType(wordType(getText())); }
    ;

LINE_COMMENT
    : '//' ~[\r\n]* -> channel(HIDDEN)
    ;

// An unterminated comment runs to the end of the file; SceneParser reports it.
BLOCK_COMMENT
    : '/*' .*? ( '*/' | EOF ) -> channel(HIDDEN)
    ;

WS
    : [ \t\r\n\f]+ -> skip
    ;

// Any other character: none of the rules above starts with it. A token rather than a lexer error
// (which costs an exception per character), so that a run of a million of them is read as fast as
// a million words; SceneParser reports each run as "unexpected characters" and drops it. Last, so
// that it only ever matches where no other rule does.
UNEXPECTED
    : .
    ;

fragment SIGN   : [+-] ;
fragment DIGIT  : [0-9] ;
fragment DIGITS : DIGIT+ ;
