/*
 * The scene language. See docs/scene-language.md for the user's description.
 *
 * (Named SceneLanguage rather than Scene: a grammar called Scene would generate a class
 * raytracer.lang.SceneParser, the name of the public entry point.)
 *
 * The grammar knows the forms of statements, not their words: a statement is a keyword followed
 * by a value (`ambient 0.1`), by a block (`sphere { ... }`), or by a name and a block
 * (`material chrome { ... }`, `light directional { ... }`). A block holds fields (a name followed
 * by one or more values, or by none for a flag) and nested statements. Which words are keywords is
 * the registry's, StatementKinds: the lexer looks every word up there and types a keyword by the
 * form of its statement (VALUE_KEYWORD, NAMED_KEYWORD, BLOCK_KEYWORD; FIELD_KEYWORD for a keyword
 * that is also a field's name, `material`, which defines a named value at the top level and is a
 * field inside a block), so that every decision of the parser is made on the next token, as with
 * keywords written in the grammar. Which fields a statement accepts, how many values each takes,
 * their types and ranges are checked by SceneBuilder and the statement's kind, which can then name
 * the statement and the field in their messages ("unknown field 'radiu' in sphere") instead of
 * failing with a bare syntax error. A new statement needs no change here.
 *
 * Around the statements, the language has names (`let`), `include`, loops (`for`), conditions
 * (`if`/`else`) and macros (`macro NAME(PARAMS) { ... }`, called as `NAME(ARGS)`): the control
 * rule. Values are expressions (the expr rule): precedence is the order of its alternatives, from
 * the tightest (`.x`, then `^`, which groups to the right) to the loosest (`+ -`); unary minus
 * binds looser than `^`, so that -2 ^ 2 is -4. Comparisons and `and or not` exist only in
 * conditions (the condition rule), so that `<` in a value always opens a vector.
 *
 * Values written side by side (`vertices <0,0,0> <1,0,0> <0,1,0>`) need no separator; a field
 * ends where the next one begins: at a word that is a field of the statement being read
 * (fieldAhead), which is why `translate <1, 0, 0>  scale -1` is two fields and not `... scale - 1`
 * (a word cannot be an operand without an operator before it).
 */
grammar SceneLanguage;

tokens { VALUE_KEYWORD, NAMED_KEYWORD, BLOCK_KEYWORD, FIELD_KEYWORD }

@lexer::members {
    /** The type of a word: IDENT, or the keyword type of the form its statement takes. */
    private static int wordType(String word) {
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
        if (takesChildren(block)) {
            return true;
        }
        return isClosed(block.getStart()) && opensStatement();
    }

    /**
     * Whether a loop, condition, name, include or macro call may start here: in the block of a
     * statement that takes nested statements (whose objects they make), unless the word ahead is
     * a field of that statement (`scale (1 + 1)` is a field, not a call).
     */
    boolean controlAllowed() {
        BlockContext block = enclosingBlock();
        if (block == null || !takesChildren(block)) {
            return false;
        }
        StatementKind kind = enclosingKind();
        return !(_input.LA(1) == IDENT && kind != null && StatementKinds.hasField(kind, _input.LT(1).getText()));
    }

    private static boolean takesChildren(BlockContext block) {
        ParserRuleContext owner = block.getParent();
        return owner instanceof StatementContext && StatementKinds.acceptsChildren(owner.getStart().getText());
    }

    /**
     * Whether the next token is the keyword of a statement, or of a loop, condition, macro or
     * include, that cannot be nested here: in a block, where {@link #childAllowed()} (or
     * {@link #controlAllowed()}) does not hold. SyntaxErrorStrategy reports it.
     */
    boolean refusedKeywordAhead() {
        int t = _input.LA(1);
        if (enclosingBlock() == null) {
            return false;
        }
        if (t == VALUE_KEYWORD || t == NAMED_KEYWORD || t == BLOCK_KEYWORD) {
            return !childAllowed();
        }
        return isControlKeyword(t) && !controlAllowed();
    }

    /** Whether a token type is a keyword of a loop, condition, name, macro or include. */
    static boolean isControlKeyword(int type) {
        return type == LET || type == FOR || type == IF || type == MACRO || type == INCLUDE || type == ELSE;
    }

    private BlockContext enclosingBlock() {
        for (ParserRuleContext c = _ctx; c != null; c = c.getParent()) {
            if (c instanceof BlockContext b) {
                return b;
            }
            if (c instanceof BodyContext) {
                return null;
            }
        }
        return null;
    }

    /**
     * The kind of the statement whose block is being parsed (a material for an inline material
     * block), or null at the top level, in a body, or when the statement is unknown.
     */
    private StatementKind enclosingKind() {
        BlockContext block = enclosingBlock();
        if (block == null) {
            return null;
        }
        ParserRuleContext owner = block.getParent();
        if (owner instanceof NamedStatementContext n) {
            return StatementKinds.find(n.keyword.getText(), n.name == null ? null : n.name.getText());
        }
        if (owner instanceof BlockStatementContext b) {
            return StatementKinds.find(b.keyword.getText(), null);
        }
        if (owner instanceof DefinitionContext d) {
            return StatementKinds.find(d.keyword.getText(), null);
        }
        if (owner instanceof BlockValueContext && owner.getParent() instanceof FieldContext f
                && f.key != null && f.key.getType() == FIELD_KEYWORD) {
            return StatementKinds.find(f.key.getText(), null);
        }
        return null;
    }

    /**
     * Whether the word ahead begins the next field (or a macro call) of the block being read,
     * rather than one more value of the field before it: a field or flag of the statement, or a
     * word followed by '(' that is not a function.
     */
    boolean fieldAhead() {
        if (_input.LA(1) != IDENT) {
            return false;
        }
        String word = _input.LT(1).getText();
        if (_input.LA(2) == LPAREN) {
            return !Functions.isFunction(word);
        }
        StatementKind kind = enclosingKind();
        return kind != null && StatementKinds.hasField(kind, word);
    }

    /** Whether the field being read (its name just read) is a flag of its statement, a field without value. */
    boolean flagKey() {
        StatementKind kind = enclosingKind();
        return kind != null && kind.flags().contains(_input.LT(-1).getText());
    }

    /** Whether the keyword ahead is followed by the start of its statement's value, name or block. */
    private boolean opensStatement() {
        int next = _input.LA(2);
        switch (_input.LA(1)) {
            case VALUE_KEYWORD:
                return next == NUMBER || next == LANGLE || next == RGB || next == HEX_COLOR || next == STRING
                        || next == LBRACE || next == IDENT || next == MINUS || next == PLUS || next == LPAREN;
            case NAMED_KEYWORD:
                return next == LBRACE || next == IDENT && _input.LA(3) == LBRACE;
            default:
                return next == LBRACE;
        }
    }

    /**
     * In an unknown statement (a misspelt keyword): whether the token ahead is still part of it. A
     * token after a block, or a word followed by a block or by '(', starts the next statement,
     * unless it comes right after the unknown keyword (the kind of a misspelt light, the name of a
     * misspelt material).
     */
    boolean unknownGoesOn() {
        Token previous = _input.LT(-1);
        if (previous == _ctx.getStart()) {
            return true;
        }
        if (previous.getType() == RBRACE) {
            return false;
        }
        return _input.LA(1) != IDENT || _input.LA(2) != LBRACE && _input.LA(2) != LPAREN;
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
    : ( statement | definition | control | unknownStatement )* EOF
    ;

statement
    : keyword=VALUE_KEYWORD value                                   # valueStatement
    | keyword=NAMED_KEYWORD name=IDENT? block                       # namedStatement
    | keyword=BLOCK_KEYWORD block                                   # blockStatement
    ;

// `material chrome { ... }`: a keyword that is also a field's name is a statement only at the top
// level (and in bodies); inside a block it is the field, whose value is the name of such a
// definition or a block.
definition
    : keyword=FIELD_KEYWORD name=IDENT? block
    ;

// Names, includes, loops, conditions, macros and macro calls: what makes the statements.
control
    : LET name=IDENT '=' expr                                                               # letControl
    | INCLUDE file=STRING                                                                   # includeControl
    | FOR variable=IDENT IN from=expr '..' to=expr ( STEP step=expr )? body                  # forControl
    | ifThen                                                                                # ifControl
    | MACRO name=IDENT '(' ( params+=IDENT ( ',' params+=IDENT )* )? ')' body               # macroControl
    | name=IDENT '(' ( args+=expr ( ',' args+=expr )* )? ')'                                # callControl
    ;

ifThen
    : IF condition then=body ( ELSE ( otherwise=body | elseIf=ifThen ) )?
    ;

// The statements of a loop, a branch or a macro: what the top level may hold.
body
    : '{' ( statement | definition | control | unknownStatement )* '}'
    ;

// A misspelt keyword: parsed here so that the builder can name it and the parser does not lose its
// way in the block that follows.
unknownStatement
    : keyword=IDENT ( block | {unknownGoesOn()}? unknownWord )*
    ;

unknownWord
    : ~( LBRACE | RBRACE | VALUE_KEYWORD | NAMED_KEYWORD | BLOCK_KEYWORD | FIELD_KEYWORD
       | LET | INCLUDE | FOR | IF | ELSE | MACRO | LPAREN | EOF )
    ;

block
    : '{' ( {controlAllowed()}? control | field | {childAllowed()}? statement )* '}'
    ;

// A field: a name and its values, written side by side; a flag (a field of no value, `open` in a
// cylinder) only where the statement has that flag, and then without a value. The values end at
// the next field's name (fieldAhead). After `material`, a word is the name of a material (or of a
// value that holds one). Only the first value may be a block: a word followed by a block is the
// next field (`material { ... }`), told from one more value at once, which a prediction would
// otherwise follow through the whole block.
field
    : key=(IDENT | FIELD_KEYWORD) ( {!flagKey()}? value ( {!fieldAhead()}? more+=expr )*
                                  | {flagKey()}? )
    ;

value
    : expr                                                  # exprValue
    | block                                                 # blockValue
    ;

// Precedence climbing by the order of the alternatives: the first binds tightest.
expr
    : operand=expr '.' component=IDENT                      # componentExpr
    | <assoc=right> base=expr '^' exponent=expr             # powerExpr
    | op=( '-' | '+' ) operand=expr                         # signExpr
    | left=expr op=( '*' | '/' ) right=expr                 # multiplyExpr
    | left=expr op=( '+' | '-' ) right=expr                 # addExpr
    | NUMBER                                                # numberExpr
    | STRING                                                # stringExpr
    | HEX_COLOR                                             # hexColorExpr
    | '<' x=expr ',' y=expr ( '>' | ',' z=expr '>' )        # vectorExpr    // <u, v>: a pair
    | RGB '(' r=expr ',' g=expr ',' b=expr ')'              # rgbExpr
    | name=IDENT '(' ( args+=expr ( ',' args+=expr )* )? ')' # callExpr
    | name=IDENT                                            # nameExpr
    | '(' inner=expr ')'                                    # parenExpr
    ;

// Only in `if`: comparisons of values, `not` tighter than `and`, `and` tighter than `or`.
condition
    : NOT operand=condition                                                      # notCondition
    | left=condition AND right=condition                                         # andCondition
    | left=condition OR right=condition                                          # orCondition
    | left=expr op=( '<' | '<=' | '>' | '>=' | '==' | '!=' ) right=expr           # compareCondition
    | '(' inner=condition ')'                                                    # parenCondition
    ;

// ----------------------------------------------------------------------------------- lexer

LET     : 'let' ;
INCLUDE : 'include' ;
FOR     : 'for' ;
IN      : 'in' ;
STEP    : 'step' ;
IF      : 'if' ;
ELSE    : 'else' ;
MACRO   : 'macro' ;
AND     : 'and' ;
OR      : 'or' ;
NOT     : 'not' ;
RGB     : 'rgb' ;

LBRACE : '{' ;
RBRACE : '}' ;
LANGLE : '<' ;
RANGLE : '>' ;
LPAREN : '(' ;
RPAREN : ')' ;
COMMA  : ',' ;
LE     : '<=' ;
GE     : '>=' ;
EQ     : '==' ;
NE     : '!=' ;
ASSIGN : '=' ;
PLUS   : '+' ;
MINUS  : '-' ;
STAR   : '*' ;
SLASH  : '/' ;
CARET  : '^' ;
DOTDOT : '..' ;
DOT    : '.' ;

// 2  0.5  .5  5.  1e-3  2.5E+2 (a sign is the unary operator: -2 is two tokens). A point followed
// by another point is not part of the number: 0..9 is 0, '..', 9 (SceneParser's lexer gives the
// point of "0." back when a second one follows).
NUMBER
    : ( DIGITS ( '.' DIGITS? )? | '.' DIGITS ) ( [eE] SIGN? DIGITS )?
    ;

// Anything that starts like a number and runs on (1e, 10px, 1.2.3) is one token, so that the
// builder reports "malformed number '10px'" instead of a number followed by a stray name. It is
// typed NUMBER; the builder rejects any NUMBER text that is not of the form above. A point in it is
// followed by a letter or digit, so that 0..9 is not one malformed number.
MALFORMED_NUMBER
    : ( DIGIT | '.' DIGIT ) [0-9a-zA-Z_]* ( '.' [0-9a-zA-Z_]+ )* -> type(NUMBER)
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
