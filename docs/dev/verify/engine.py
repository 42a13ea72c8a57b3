import math, numpy as np
S56=0.91287092917527685576161630466800355658790782499663875
def dot(a,b): return a[0]*b[0]+a[1]*b[1]+a[2]*b[2]
def cross(a,b): return np.array([a[1]*b[2]-a[2]*b[1],a[2]*b[0]-a[0]*b[2],a[0]*b[1]-a[1]*b[0]])
class Sim:
    def __init__(s,Y,nu,E,MU,RMU=None,CED=None,rolling=None,cohesion=None,wall=None,wall_type=1,g=None,dt=1e-5,skin=0.002):
        s.Y,s.nu,s.E,s.MU,s.RMU,s.CED=Y,nu,E,MU,RMU,CED
        s.rolling,s.cohesion,s.wall,s.wtype,s.g,s.dt,s.skin=rolling,cohesion,wall,wall_type,g,dt,skin
        s.x=[];s.v=[];s.w=[];s.r=[];s.m=[];s.t=[]
    def add(s,typ,x,d,rho,v=(0,0,0),w=(0,0,0)):
        r=0.5*d
        s.t.append(typ);s.r.append(r);s.m.append(4.0*math.pi/3.0*r*r*r*rho)
        s.x.append(np.array(x,float));s.v.append(np.array(v,float));s.w.append(np.array(w,float))
    def mat(s,i,j):
        Y,nu=s.Y,s.nu
        Yeff=1./((1.-pow(nu[i],2.))/Y[i]+(1.-pow(nu[j],2.))/Y[j])
        Geff=1./(2.*(2.-nu[i])*(1.+nu[i])/Y[i]+2.*(2.-nu[j])*(1.+nu[j])/Y[j])
        L=math.log(s.E[i][j]); beta=L/math.sqrt(pow(L,2.)+pow(math.pi,2.))
        return Yeff,Geff,beta
    def setup(s):
        n=len(s.x); s.n=n
        s.hist={}   # pair (i,j) -> dict(shear, rt)
        s.flag={}
        s.whist=[dict(shear=np.zeros(3),rt=np.zeros(3)) for _ in range(n)]
        s.xhold=[xx.copy() for xx in s.x]
        s.cutneighmax=2*max(s.r)+s.skin
        s.nbuild=1
        s.f,s.tq=s.force(False)
    def contact(s,sd,i,j,is_wall,upd,fi,ti,fj,tj):
        # sd: dict with delta, r, rinv, radi, radj, meff, deltan_in (wall), vj, wj
        it=s.t[i]; jt=s.wtype if is_wall else s.t[j]
        Yeff,Geff,beta=s.mat(it,jt)
        en=sd['delta']*sd['rinv']
        vr=s.v[i]-sd['vj']
        vn=dot(vr,en); vt=vr-vn*en
        deltan=sd['radsum']-sd['r']
        d=sd['delta']; rinv=sd['rinv']
        if is_wall:
            cr=sd['radi']-0.5*sd['deltan_in']; wr=cr*s.w[i]*rinv; cri=cr; crj=0
        else:
            cri=sd['radi']-0.5*deltan; crj=sd['radj']-0.5*deltan
            wr=(cri*s.w[i]+crj*s.w[j])*rinv
        vtr=np.array([vt[0]-(d[2]*wr[1]-d[1]*wr[2]),vt[1]-(d[0]*wr[2]-d[2]*wr[0]),vt[2]-(d[1]*wr[0]-d[0]*wr[1])])
        radi=sd['radi']; radj=sd['radj']
        reff=radi if is_wall else radi*radj/(radi+radj)
        meff=sd['meff']
        sq=math.sqrt(reff*deltan)
        Sn=2.*Yeff*sq; St=8.*Geff*sq; kn=4./3.*Yeff*sq; kt=St
        gamman=-2.*S56*beta*math.sqrt(Sn*meff); gammat=-2.*S56*beta*math.sqrt(St*meff)
        Fn=-gamman*vn+kn*deltan
        dFi=np.zeros(3); dTi=np.zeros(3); dFj=np.zeros(3); dTj=np.zeros(3)
        dFi=dFi+Fn*en
        if not is_wall: dFj=dFj+(-dFi)
        # cohesion
        if s.cohesion=='sjkr':
            rr=sd['r']; ri=radi; rj=radj
            if is_wall: A=(ri*ri-rr*rr)*math.pi*1.0
            else: A=-math.pi/4*((rr-ri-rj)*(rr+ri-rj)*(rr-ri+rj)*(rr+ri+rj))/(rr*rr)
            Fc=-s.CED[it][jt]*A
            dFi=dFi+Fc*en
            if not is_wall: dFj=dFj-Fc*en
        h=sd['hist']
        # tangential history
        if upd:
            h['shear']=h['shear']+vtr*s.dt
            rs=dot(h['shear'],en); h['shear']=h['shear']-rs*en
        sh=h['shear']; shrmag=math.sqrt(dot(sh,sh))
        Ft=-(kt*sh); xmu=s.MU[it][jt]
        if kt*shrmag > xmu*abs(Fn):
            if shrmag!=0.0:
                Ft=Ft*(xmu*abs(Fn)/(kt*shrmag))
                if upd: h['shear']=-Ft/kt
            else: Ft=np.zeros(3)
        else:
            Ft=Ft-gammat*vtr
        tor=cross(en,Ft)
        dFi=dFi+Ft; dTi=dTi+(-cri*tor)
        if not is_wall: dFj=dFj+(-Ft); dTj=dTj+(-crj*tor)
        # rolling
        if s.rolling:
            rmu=s.RMU[it][jt]
            rt=np.zeros(3)
            if s.rolling=='cdt':
                if is_wall:
                    wrm=math.sqrt(dot(wr,wr))
                    if wrm>0.:
                        F=deltan*kn
                        rt=np.array([rmu*F*wr[k]/wrm*reff for k in range(3)])
                        rt=rt-en*dot(rt,en)
                else:
                    wroll=s.w[i]-s.w[j]; wrm=math.sqrt(dot(wroll,wroll))
                    if wrm>0.:
                        rt=wroll*(rmu*kn*deltan*reff/wrm)
                        rt=rt-en*dot(rt,en)
            elif s.rolling=='epsd2':
                wroll= wr if is_wall else s.w[i]-s.w[j]
                wt=wroll-en*dot(wroll,en)
                kr=kt*reff*reff
                rt=h['rt']+wt*(s.dt*kr)
                mag=math.sqrt(dot(rt,rt)); mx=abs(Fn)*reff*rmu
                if mag>mx: rt=rt*(mx/mag)
                if upd: h['rt']=rt.copy()
            dTi=dTi-rt
            if not is_wall: dTj=dTj+rt
        fi+=dFi; ti+=dTi
        if not is_wall: fj+=dFj; tj+=dTj
    def force(s,upd):
        n=s.n
        f=[np.zeros(3) for _ in range(n)]; t=[np.zeros(3) for _ in range(n)]
        for i in range(n):
            for j in range(i+1,n):
                d=s.x[i]-s.x[j]; rsq=d[0]*d[0]+d[1]*d[1]+d[2]*d[2]; rs=s.r[i]+s.r[j]
                if rsq<rs*rs:
                    rr=math.sqrt(rsq)
                    h=s.hist.setdefault((i,j),dict(shear=np.zeros(3),rt=np.zeros(3)))
                    s.flag[(i,j)]=True
                    mi,mj=s.m[i],s.m[j]
                    sd=dict(delta=d,r=rr,rinv=1.0/rr,radi=s.r[i],radj=s.r[j],radsum=rs,meff=mi*mj/(mi+mj),vj=s.v[j],hist=h)
                    s.contact(sd,i,j,False,upd,f[i],t[i],f[j],t[j])
        if s.g is not None:
            for i in range(n): f[i][2]+=s.m[i]*s.g
        if s.wall is not None:
            for i in range(n):
                pos=s.x[i][2]; par=s.wall
                dw=np.array([0.,0.,par-pos])
                gap=(pos-par-s.r[i]) if pos>par else (par-pos-s.r[i])
                if gap>s.cutneighmax: continue
                if gap<=0:
                    sdn=-gap; dl=-dw; rr=s.r[i]-sdn
                    sd=dict(delta=dl,r=rr,rinv=1.0/rr,radi=s.r[i],radj=0.,radsum=s.r[i],meff=s.m[i],vj=np.zeros(3),hist=s.whist[i],deltan_in=sdn)
                    s.contact(sd,i,None,True,upd,f[i],t[i],None,None)
                else:
                    s.whist[i]=dict(shear=np.zeros(3),rt=np.zeros(3))
        return f,t
    def rebuild_check(s):
        trig=0.25*s.skin*s.skin; flag=False
        for i in range(s.n):
            d=s.x[i]-s.xhold[i]
            if d[0]*d[0]+d[1]*d[1]+d[2]*d[2]>trig: flag=True
        if flag:
            s.nbuild+=1
            s.xhold=[xx.copy() for xx in s.x]
            newh={}
            for (i,j),h in s.hist.items():
                d=s.x[i]-s.x[j]; rsq=d[0]*d[0]+d[1]*d[1]+d[2]*d[2]; rs=s.r[i]+s.r[j]
                if s.flag.get((i,j)) and rsq<rs*rs: newh[(i,j)]=h
            s.hist=newh; s.flag={k:True for k in newh}
    def step(s):
        dtf=0.5*s.dt
        for i in range(s.n):
            s.v[i]=s.v[i]+dtf/s.m[i]*s.f[i]; s.x[i]=s.x[i]+s.dt*s.v[i]
            s.w[i]=s.w[i]+(dtf/0.4)/(s.r[i]*s.r[i]*s.m[i])*s.tq[i]
        s.rebuild_check()
        s.f,s.tq=s.force(True)
        for i in range(s.n):
            s.v[i]=s.v[i]+dtf/s.m[i]*s.f[i]
            s.w[i]=s.w[i]+(dtf/0.4)/(s.r[i]*s.r[i]*s.m[i])*s.tq[i]
def read_dump(fn):
    ref={}
    for blk in open(fn).read().split('ITEM: TIMESTEP\n')[1:]:
        ln=blk.rstrip('\n').split('\n'); step=int(ln[0]); n=int(ln[2])
        for l in ln[8:8+n]:
            p=l.split(); ref[(step,int(p[0]))]=[float(q) for q in p[1:]]
    return ref
