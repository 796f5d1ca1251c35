// The .norm language: social norms as Soar-style productions over a typed
// working memory. docs/language.md is the reference; this grammar is the
// syntax only. Contextual words (multiple, unique, best, tie, keep-previous,
// units such as m/s ...) are plain NAMEs here and are validated when the AST
// is built, so a misspelling gets "did you mean" instead of a token dump.
grammar Norm;

file        : header? decl* EOF ;
header      : NORM modulePath STRING? ;

decl        : importDecl | constDecl | enumDecl | inputDecl | derivedDecl | memoryDecl
            | outputDecl | behaviorDecl | operatorDecl | ruleDecl | preferDecl | tiersDecl
            | policyDecl | testDecl | pragmaDecl ;

importDecl  : IMPORT (modulePath | STRING) ;
modulePath  : name (DOT name)* ;
constDecl   : CONST name EQ value ;
enumDecl    : ENUM name LBRACE (name COMMA?)* RBRACE ;
inputDecl   : INPUT name name? LBRACE attrDecl* RBRACE ;     // optional word: multiple
derivedDecl : DERIVED LBRACE attrDecl* RBRACE ;
memoryDecl  : MEMORY LBRACE attrDecl* RBRACE ;
outputDecl  : OUTPUT LBRACE attrDecl* RBRACE ;
attrDecl    : CARET name name name* (EQ value)? ;            // ^attr type [unique] [= default]
behaviorDecl: BEHAVIOR name STRING? LBRACE setting* RBRACE ;
setting     : CARET name value ;

operatorDecl: OPERATOR name (IN name)? STRING? condition+ ARROW action* ;
ruleDecl    : RULE name STRING? condition+ ARROW action* ;

condition   : MINUS LBRACE condition+ RBRACE                 # negatedConjunction
            | MINUS? LPAREN condId attrTest* RPAREN           # pattern
            ;
condId      : STATE VAR? | VAR ;
attrTest    : CARET name (DOT name)* test ;
test        : LBRACE simpleTest+ RBRACE                      # conjunctiveTest
            | simpleTest                                     # singleTest
            ;
simpleTest  : relation? operand offset?                      # relationalTest
            | DISJ_OPEN value+ DISJ_CLOSE                    # disjunctionTest
            ;
// `<t> + 2 s`, `social-zone - 0.5 m`, `2 s + <t>`. The checker accepts only
// a constant added to or subtracted from one operand; the other forms
// (`<a> + <b>`, `*`, `/`, a bare second number) parse so that it can say why.
offset      : (PLUS | MINUS | STAR | SLASH) operand
            | NUMBER unit?                                   // `<t> -2 s`: the sign is the operator
            ;
relation    : EQ | NE | LT | LE | GT | GE | SAMETYPE ;
operand     : VAR | value ;
value       : quantity | TRUE | FALSE | STRING | name ;
quantity    : NUMBER unit? ;
unit        : name (SLASH name (CARET NUMBER)?)? ;

action      : name                                           # behaviorAction
            | LPAREN (VAR | STATE)? actionAttr+ RPAREN        # writeAction
            ;
actionAttr  : CARET name operand ;

preferDecl  : PREFER name preference (WHEN condition+)? ;
preference  : (GT | LT) name                                 # binaryPreference
            | EQ (name | quantity)                           # indifferentPreference
            | name                                           # unaryPreference
            | BANG                                           # requirePreference
            | TILDE                                          # prohibitPreference
            ;
tiersDecl   : TIERS name (GT name)+ ;
policyDecl  : ON name name ;                                 // on tie first, on none normal
pragmaDecl  : PRAGMA name name name ;                        // pragma warning gap off

testDecl    : TEST STRING LBRACE testStep* RBRACE ;
testStep    : GIVEN (name quantity)? givenObject*            # givenStep   // given at 2.5 s ...
            | EXPECT IMPASSE name (LBRACE name+ RBRACE)?      # expectImpasse
            | EXPECT CARET name value                        # expectOutput
            | EXPECT name                                    # expectOperator
            ;
givenObject : LPAREN name (CARET name value)* RPAREN ;

name        : NAME ;

// ---- lexer ----
NORM      : 'norm' ;
IMPORT    : 'import' ;
CONST     : 'const' ;
ENUM      : 'enum' ;
INPUT     : 'input' ;
OUTPUT    : 'output' ;
DERIVED   : 'derived' ;
MEMORY    : 'memory' ;
BEHAVIOR  : 'behavior' ;
OPERATOR  : 'operator' ;
RULE      : 'rule' ;
PREFER    : 'prefer' ;
TIERS     : 'tiers' ;
IN        : 'in' ;
ON        : 'on' ;
WHEN      : 'when' ;
STATE     : 'state' ;
TRUE      : 'true' ;
FALSE     : 'false' ;
TEST      : 'test' ;
GIVEN     : 'given' ;
EXPECT    : 'expect' ;
IMPASSE   : 'impasse' ;
PRAGMA    : 'pragma' ;

ARROW      : '-->' ;
DISJ_OPEN  : '<<' ;
DISJ_CLOSE : '>>' ;
SAMETYPE   : '<=>' ;
LE         : '<=' ;
GE         : '>=' ;
NE         : '<>' ;
VAR        : '<' [a-zA-Z] [a-zA-Z0-9_-]* '>' ;
LT         : '<' ;
GT         : '>' ;
EQ         : '=' ;
LPAREN     : '(' ;
RPAREN     : ')' ;
LBRACE     : '{' ;
RBRACE     : '}' ;
CARET      : '^' ;
DOT        : '.' ;
COMMA      : ',' ;
SLASH      : '/' ;
BANG       : '!' ;
TILDE      : '~' ;
NUMBER     : '-'? [0-9]+ ('.' [0-9]+)? ([eE] [+-]? [0-9]+)? ;
MINUS      : '-' ;
PLUS       : '+' ;
STAR       : '*' ;
NAME       : [a-zA-Z] [a-zA-Z0-9_-]* ;
STRING     : '"' (~["\\\r\n] | '\\' ["\\])* '"' ;
// A string that reaches the end of the line, or holds an unknown escape: the
// front end reports it once and repairs it, so parsing goes on.
BAD_STRING : '"' (~["\\\r\n] | '\\' ~[\r\n])* ('"' | '\\')? ;
COMMENT    : '#' ~[\r\n]* -> channel(HIDDEN) ;
WS         : [ \t\r\n]+ -> channel(HIDDEN) ;
// Anything else is one bad character, reported by the front end.
BAD_CHAR   : . ;
